#pragma once
// The subcommands, each returning an exit status.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace neuroloop::loop {
class first_rank_session;
}
namespace neuroloop::scenario {
struct scenario_spec;
}

namespace neuroloop::app {

struct run_args {
    std::string scene, out;
    std::string set;  ///< scene keys overridden, as a YAML map ("{brain_scale: 1}"); empty: none
    std::optional<double> duration_s;
    std::optional<unsigned long long> seed;
    std::size_t threads = 0;  ///< 0: the hardware threads
    bool realtime = false, no_video = false;
    bool overwrite = false;         ///< --out may hold an earlier run, deleted first
    std::vector<std::string> argv;  ///< the whole command line, for summary.json
    std::string camera;  ///< "SOURCE" or "CAMERA=SOURCE": live input in place of a rendered camera
    std::string serve;   ///< "[HOST:]PORT": serve the live page there while the trial runs
    bool serve_remote = false;  ///< --serve may listen on an address other than loopback
    bool ros2 = false;          ///< --ros2: the scene's ros2: section, or its defaults
    std::vector<std::string> exports;  ///< "nwb", "sonata": the run also written in those formats
};

/// The run's scene with its --set overrides applied.
scenario::scenario_spec read_run_scene(const run_args& a);

struct bench_args {
    std::string baseline = "bench/baseline.json";
    std::string json_out;
    std::string machines;  ///< the machine records' folder; empty: machines/ beside the baseline
    std::string history;   ///< a file each run's JSON is appended to, one line a run
    std::string filter;    ///< only the entries whose name contains it
    bool update_baseline = false;
    bool quick = false;    ///< the scene entries at their own size only: no scaling, sensing or pipeline
    std::size_t repeats = 3;
    bool scenes = true, sensing = true, pipeline = true;  ///< which parts to run
};

/// `ranks`: this is rank 0 of several (run_on_ranks).
int run_command(const run_args& a, const std::atomic<bool>& interrupt, loop::first_rank_session* ranks = nullptr);
/// `run` under mpirun with several ranks: rank 0 runs the trial, the others their share of its brain.
int run_on_ranks(const run_args& a, const std::atomic<bool>& interrupt);
/// `wiring`: also print each scene's channels with their writer, readers and rate.
int check_command(const std::vector<std::string>& scenes, bool wiring, const std::atomic<bool>& interrupt);
int bench_command(const bench_args& a, const std::atomic<bool>& interrupt);
/// Everything registered by name, or what the one called `name` takes (exit 2 if none is).
int info_command(const std::string& name);

}  // namespace neuroloop::app
