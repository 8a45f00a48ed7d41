#pragma once
// summary.json of the run-directory contract.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <optional>
#include <span>

#include "neuroloop/brain/brain_state.hpp"
#include "neuroloop/loop/live_view.hpp"
#include "neuroloop/loop/trial_state.hpp"
#include "neuroloop/ros2/plugin_api.hpp"
#include "neuroloop/scenario/scenario.hpp"
#include "provenance.hpp"
#include "realtime_lag.hpp"
#include "recorder.hpp"

namespace neuroloop::loop {

/// What the trial measured about itself.
struct run_profile {
    std::uint64_t seed = 0, steps = 0, brain_steps_per_step = 1, deadline_misses = 0;
    std::size_t threads = 1;
    double setup_s = 0, run_s = 0;                                  ///< wall time
    double run_cpu_s = 0;  ///< CPU time of all the process's threads over run_s (a live view's pauses included)
    stage_times stages;
    double world_ode_s = 0, encode_s = 0;  ///< inside ODE itself; on the video encoder's thread
    double max_lag_ms = 0;  ///< --realtime: how far the loop fell behind the wall clock at worst
    realtime_lag lag;       ///< --realtime: each step's lag
    bool fell_behind = false;  ///< --realtime: some step ended past realtime_lag::bound_ms
    std::size_t filmed_skipped = 0;  ///< filmed frames not taken while behind
    std::optional<neuroloop_ros2_counts> ros2;  ///< with a ros2: section
    std::size_t render_frames = 0;
    struct video_info {
        std::string path, codec, error;  ///< error: the first encoding or writing failure
        std::size_t frames = 0, dropped = 0, lost = 0;  ///< frames: in the file; lost: queued but not written
        double start_s = 0;  ///< the trial time of the first frame: the file's time 0, for its sound track too
        bool sound = false;  ///< the file has a sound track
        double sound_s = 0;  ///< wall time spent mixing the track and adding it to the file
    } video;
    bool realtime = false, interrupted = false;
    bool stopped = false;  ///< ended early from the live page (its outputs are complete up to then)
    std::optional<live_stats> live;  ///< served with --serve
    std::string failure;  ///< the numerical failure that ended the run (its outputs are complete up to it)
    std::string error;    ///< the write or internal error that broke the run off (its outputs stay .part)
    std::vector<std::pair<std::string, double>> metrics;  ///< the scenario's own measures, by name
    struct provenance provenance;
};

/// "completed", "interrupted", "stopped", "numerical_failure" (all with complete outputs up to their end)
/// or "failed" (an error broke the run off; its CSV files are left as .part).
std::string run_status(const run_profile& p);

/// Writes summary.json; names and strings that are not valid UTF-8 are written with U+FFFD.
void write_summary(const std::string& path, const trial_state& state, const recorder& rec, const run_profile& p);

}  // namespace neuroloop::loop
