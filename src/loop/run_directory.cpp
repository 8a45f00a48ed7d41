#include "run_directory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <array>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "neuroloop/core/error.hpp"

namespace neuroloop::loop {

namespace fs = std::filesystem;

namespace {
constexpr std::array<std::string_view, 12> run_files = {"summary.json", "spikes.csv", "traces.csv", "events.csv",     "raster.png",
                                                        "figure.png",   "video.mp4",  "video.avi",  "dvs_events.csv", "report.html",
                                                        "run.nwb",      "spikes.h5"};  // the last two: run --export
constexpr std::string_view inputs_dir = "inputs";  // the provenance copies of the scene and brain files

std::string listed(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size() && i < 5; ++i) s += (i ? ", " : "") + names[i];
    if (names.size() > 5) s += fmt::format(" and {} more", names.size() - 5);
    return s;
}

// a name neuroloop writes into a run directory: a file of the contract, its .part file, inputs/
bool is_run_file(const std::string& name) {
    std::string_view n = name;
    if (n.ends_with(".part")) n.remove_suffix(5);
    if (n == inputs_dir) return true;
    if (std::find(run_files.begin(), run_files.end(), n) != run_files.end()) return true;
    // one per recorded DVS sensor, each with its sidecar
    return (n == "dvs_events.json" || n.starts_with("dvs_events_")) && (n.ends_with(".csv") || n.ends_with(".json"));
}
}  // namespace

void prepare_run_directory(const std::string& dir, bool overwrite) {
    const core::source_loc at{"--out"};
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(dir, ec))) {
        fs::create_directories(dir, ec);
        if (ec) throw core::input_error(at, fmt::format("cannot create the run directory {}: {}", dir, ec.message()), "a directory that can be written");
        return;
    }
    // an existing directory this process may not write in would fail at its first file
    if (fs::is_directory(dir, ec) && ::access(dir.c_str(), W_OK | X_OK) != 0)
        throw core::input_error(at, fmt::format("cannot write in {}: {}", dir, std::strerror(errno)), "a directory that can be written");
    // the run directory is written through no link: whoever can replace a link could redirect the run
    if (fs::is_symlink(fs::symlink_status(dir, ec))) throw core::input_error(at, fmt::format("{} is a link", dir), "the directory itself, not a link to it");
    if (!fs::is_directory(dir, ec)) throw core::input_error(at, fmt::format("{} is not a directory", dir), "a new or empty directory");
    std::vector<std::string> ours, theirs;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        (is_run_file(name) ? ours : theirs).push_back(name);
    }
    if (ec) throw core::input_error(at, fmt::format("cannot read {}: {}", dir, ec.message()), "a directory that can be read");
    std::sort(ours.begin(), ours.end());
    std::sort(theirs.begin(), theirs.end());
    if (ours.empty() && theirs.empty()) return;
    if (!overwrite)
        throw core::input_error(at, fmt::format("{} is not empty (it holds {}): a new run would sit beside what is there", dir, listed(ours.empty() ? theirs : ours)),
                                theirs.empty() ? "a new or empty directory, or --overwrite to replace the earlier run"
                                               : "a new or empty directory");
    if (!theirs.empty())
        throw core::input_error(at, fmt::format("--overwrite: {} holds {}, which neuroloop did not write; nothing was deleted", dir, listed(theirs)),
                                "a directory holding only an earlier run, or a new one");
    // links are removed as links: never what they point to
    for (const auto& name : ours) {
        fs::remove_all(fs::path(dir) / name, ec);
        if (ec) throw core::input_error(at, fmt::format("--overwrite: cannot delete {}/{}: {}", dir, name, ec.message()), "a directory that can be written");
    }
}

}  // namespace neuroloop::loop
