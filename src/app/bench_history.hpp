#pragma once
// `neuroloop bench --history FILE`: each run's JSON appended as one line with the commit and
// date, so tools/plot_bench_history.py can draw every entry over the commits.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace neuroloop::app {

/// `git describe --always --dirty` of the checkout holding `dir`, else the revision this
/// binary was configured from.
std::string source_revision(const std::filesystem::path& dir);

/// Appends `result` with "commit", "date" (UTC, ISO 8601) and "machine" as one JSON line.
void append_history(const std::string& file, nlohmann::json result, const std::filesystem::path& source_dir, const nlohmann::json& machine);

}  // namespace neuroloop::app
