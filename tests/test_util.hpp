#pragma once
// Helpers shared by the tests: temporary files and running the real executable.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace neuroloop::test {

/// A fresh directory under the system temp folder, removed at scope exit.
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

/// Runs the neuroloop binary with `args` (a shell fragment).
inline command_result run_neuroloop(const std::string& args) {
    command_result r;
    const std::string cmd = std::string(NEUROLOOP_BINARY) + " " + args + " 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

inline std::string read_file(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Path of a file in the source tree.
inline std::string source(const std::string& rel) { return std::string(NEUROLOOP_SOURCE_DIR) + "/" + rel; }

}  // namespace neuroloop::test
