#pragma once
// The pipeline part of `neuroloop bench`: each seed scene filmed at 1 and 2 threads and unfilmed
// at 2, side by side in one run, against the targets the baseline file sets.
#include <atomic>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace neuroloop::app {

/// Runs baseline["pipeline"] (scenes, duration, targets), prints a table and returns the results
/// with `target_met` per scene; an empty array when the baseline lists none.
nlohmann::json pipeline_benchmarks(const nlohmann::json& baseline, const std::filesystem::path& base_dir, std::size_t repeats,
                                   const std::atomic<bool>& interrupt);

}  // namespace neuroloop::app
