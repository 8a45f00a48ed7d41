#pragma once
// Helpers shared by the tests: temporary files and running the real executable.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace neuroloop::test {

/// A fresh directory under the system temp folder, removed at scope exit.
/// An environment variable set for a scope, then restored.
struct scoped_env {
    scoped_env(std::string name, const std::string& value) : name_(std::move(name)) {
        if (const char* v = std::getenv(name_.c_str())) old_ = v;
        ::setenv(name_.c_str(), value.c_str(), 1);
    }
    ~scoped_env() { old_ ? ::setenv(name_.c_str(), old_->c_str(), 1) : ::unsetenv(name_.c_str()); }
    scoped_env(const scoped_env&) = delete;
    scoped_env& operator=(const scoped_env&) = delete;

private:
    std::string name_;
    std::optional<std::string> old_;
};

struct temp_dir {
    std::filesystem::path path;
    temp_dir() {
        char tmpl[] = "/tmp/neuroloop-test-XXXXXX";
        path = ::mkdtemp(tmpl);
    }
    ~temp_dir() { std::filesystem::remove_all(path); }
    std::string file(const std::string& name, const std::string& content) const {
        const auto p = path / name;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p) << content;
        return p.string();
    }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

struct command_result {
    int status = -1;
    std::string output;  ///< stdout and stderr
};

/// Runs a shell command, capturing stdout and stderr.
inline command_result run_command(const std::string& command) {
    command_result r;
    FILE* p = ::popen((command + " 2>&1").c_str(), "r");
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

/// Runs the neuroloop binary with `args` (a shell fragment).
inline command_result run_neuroloop(const std::string& args) { return run_command(std::string(NEUROLOOP_BINARY) + " " + args); }

/// Starts the neuroloop binary with `args`, its output silenced, and returns its pid without
/// waiting: for tests that signal or kill a run.
inline pid_t start_neuroloop(const std::vector<std::string>& args) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        std::freopen("/dev/null", "w", stdout);
        std::freopen("/dev/null", "w", stderr);
        std::vector<char*> argv{const_cast<char*>("neuroloop")};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(NEUROLOOP_BINARY, argv.data());
        ::_exit(127);
    }
    return pid;
}

inline std::string read_file(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A run directory's traces.csv as probe → (t_ms → value), for the probes that contain `filter`.
inline std::map<std::string, std::map<long, double>> read_traces(const std::string& dir, const std::string& filter = "") {
    std::map<std::string, std::map<long, double>> out;
    std::istringstream in(read_file(dir + "/traces.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        const auto a = line.find(','), b = line.find(',', a + 1);
        const std::string probe = line.substr(a + 1, b - a - 1);
        if (probe.find(filter) == std::string::npos) continue;
        out[probe][std::lround(std::stod(line.substr(0, a)))] = std::stod(line.substr(b + 1));
    }
    return out;
}

/// Path of a file in the source tree.
inline std::string source(const std::string& rel) { return std::string(NEUROLOOP_SOURCE_DIR) + "/" + rel; }

/// A copy in `dir` of the scene `rel` (under scenes/), its relative paths made absolute and each
/// `from` replaced by its `to`; a `from` that is not in the scene fails the test.
inline std::string scene_variant(const temp_dir& dir, const std::string& rel, const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string s = read_file(source("scenes/" + rel));
    const auto replace_all = [&s](const std::string& a, const std::string& b) {
        for (std::size_t p = 0; (p = s.find(a, p)) != std::string::npos; p += b.size()) s.replace(p, a.size(), b);
    };
    replace_all("../", source(""));
    replace_all("file: assets/", "file: " + source("scenes/assets/"));
    for (const auto& [from, to] : edits) {
        const auto at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) s.replace(at, from.size(), to);
    }
    return dir.file(rel, s);
}

}  // namespace neuroloop::test
