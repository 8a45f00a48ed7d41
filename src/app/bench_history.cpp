#include "bench_history.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "loop/provenance.hpp"
#include "neuroloop/core/error.hpp"

namespace neuroloop::app {

std::string source_revision(const std::filesystem::path& dir) {
    // the binary's own revision is taken at configure time and goes stale with each commit
    const std::string command = fmt::format("git -C '{}' describe --always --dirty 2>/dev/null", dir.empty() ? "." : dir.string());
    std::string out;
    if (FILE* p = ::popen(command.c_str(), "r")) {
        char buf[256];
        while (std::fgets(buf, sizeof buf, p)) out += buf;
        if (::pclose(p) != 0) out.clear();
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out.empty() ? loop::git_revision : out;
}

void append_history(const std::string& file, nlohmann::json result, const std::filesystem::path& source_dir, const nlohmann::json& machine) {
    result["commit"] = source_revision(source_dir);
    result["date"] = fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now()));
    result["machine"] = machine;
    std::ofstream out(file, std::ios::app);
    if (!out) throw core::input_error({file}, "cannot append to the history file", "a writable file for --history");
    out << result.dump() << "\n";
}

}  // namespace neuroloop::app
