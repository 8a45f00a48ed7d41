// A scene's brain written in PyNN (`brain: {pynn: script.py}`), as NRP experiments have it: the
// script runs in Python with pyNN.neuroloop in export mode, which prints the brain it builds as
// JSON instead of simulating it. Python is a separate process, so a scene without a PyNN brain
// loads no interpreter, and the script's errors come back located in the script.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sections.hpp"

extern char** environ;

namespace neuroloop::scenario {

namespace {

// Debian's interpreter, where python3-pynn installs PyNN, unless NEUROLOOP_PYTHON names another
std::string python_program() {
    if (const char* p = std::getenv("NEUROLOOP_PYTHON"); p && *p) return p;
    return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
}

// runs pyNN.neuroloop's exporter on SCRIPT and returns what it prints; its stderr is the user's
struct export_result {
    std::string out;
    int status = 0;
};

export_result run_exporter(const std::string& python, const std::string& script, const source_loc& at) {
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) throw core::input_error(at, fmt::format("cannot start Python: {}", std::strerror(errno)));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
    // this build's backend, whatever another checkout's set-up registered
    std::string c = "-c", code = "import sys; sys.path.insert(0, sys.argv.pop(1)); import pynn_path; "
                                 "from pyNN.neuroloop.export import main; sys.exit(main(sys.argv[1]))";
    std::string dir = NEUROLOOP_PYTHON_DIR, program = python;
    char* argv[] = {program.data(), c.data(), code.data(), dir.data(), const_cast<char*>(script.c_str()), nullptr};
    pid_t pid = 0;
    const int spawned = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipe_fds[1]);
    if (spawned != 0) {
        close(pipe_fds[0]);
        throw core::input_error(at, fmt::format("cannot run {}: {}", python, std::strerror(spawned)),
                                "Python 3 with PyNN (python3-pynn); NEUROLOOP_PYTHON names the interpreter");
    }
    export_result r;
    char buffer[1 << 16];
    for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        r.out.append(buffer, static_cast<std::size_t>(n));
    }
    close(pipe_fds[0]);
    while (waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
    }
    return r;
}

}  // namespace

brain::brain_spec read_pynn_brain(const yaml_value& script_key, const std::string& script) {
#ifdef NEUROLOOP_FUZZING
    script_key.fail("PyNN scripts are not run in a fuzzing build", "a brain file");
#endif
    const std::string python = python_program();
    const export_result r = run_exporter(python, script, script_key.loc());
    const auto json = nlohmann::json::parse(r.out, nullptr, false);
    if (json.is_discarded() || !json.is_object()) {
        const bool exited = WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0;
        script_key.fail(exited ? "the PyNN exporter printed no brain" : fmt::format("the PyNN script failed in {} (its error is printed above)", python),
                        "a PyNN script that pyNN.neuroloop can run (set-up installs it)");
    }
    if (const auto e = json.find("error"); e != json.end())
        throw core::input_error({e->value("file", script), e->value("line", 0), e->value("col", 0)}, e->value("what", "refused"),
                                e->value("expected", ""));
    // JSON is YAML: the brain reader checks it as it checks a brain file, named after the script
    return read_brain(yaml_value::load_text(json.at("brain").dump(1) + "\n", script + " (as exported)"));
}

}  // namespace neuroloop::scenario
