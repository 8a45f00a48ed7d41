#include "neuroloop/app/cli.hpp"

#include <cmath>
#include <csignal>
#include <cstdlib>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.hpp"
#include "neuroloop/core/error.hpp"
#include "neuroloop/core/interrupt.hpp"
#include "neuroloop/core/ranks.hpp"
#include "neuroloop/core/thread_team.hpp"

namespace neuroloop::app {

namespace {
std::atomic<bool> interrupted{false};
// remembers which signal came, so that SIGTERM can end with its own status (143, not 130)
extern "C" void on_signal(int sig) {
    core::pending_signal().store(sig);
    interrupted.store(true);
}

// what the scene file also allows for duration_s (scenes/README.md)
constexpr double max_duration_s = 1e7;

// NaN passes CLI11's PositiveNumber (NaN <= 0 is false), and its range text prints 1.8e308 whole
const CLI::Validator duration_check(
    [](std::string& s) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(s, v) || !std::isfinite(v) || v <= 0 || v > max_duration_s)
            return fmt::format("{}: expected a number of seconds in (0, 1e7], as the scene's duration_s", core::echo(s));
        return {};
    },
    "SECONDS");

// `--out ""` would otherwise fall back to the default folder, as if --out had not been given
const CLI::Validator folder_check([](std::string& s) -> std::string { return s.empty() ? "an empty path: expected the folder for the run" : std::string(); }, "DIR");

// a seed is a whole number as the scene's seed: key is (0 to 2^53); "-1" would wrap to 2^64 - 1
const CLI::Validator seed_check(
    [](std::string& s) -> std::string {
        const bool digits = !s.empty() && s.size() <= 16 && s.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || std::stoull(s) > 9007199254740992ULL)
            return fmt::format("{}: expected a whole number in [0, 2^53]", core::echo(s));
        return {};
    },
    "N");

// more workers than cores only take turns on them (1000x slower at 256 on 2 cores); results do
// not depend on the count, so it is clamped, with a word
std::size_t usable_threads(std::size_t asked) {
    const std::size_t cores = core::usable_cores();
    if (asked <= cores) return asked;
    fmt::print(stderr, "neuroloop: warning: --threads {} is more than the {} cores this process may use; using {}\n", asked, cores, cores);
    return cores;
}

// mpirun started several of us, but this build has no MPI to join them with: each would run the
// whole trial into the same run directory
bool launched_without_mpi(const core::ranks& ranks) {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (ranks.several() || !size || std::atoi(size) <= 1) return false;
    if (std::getenv("OMPI_COMM_WORLD_RANK") && std::atoi(std::getenv("OMPI_COMM_WORLD_RANK")) == 0)
        fmt::print(stderr, "neuroloop: mpirun started {} ranks, but this neuroloop was built without MPI (expected a build with NEUROLOOP_MPI on, or no mpirun)\n", size);
    return true;
}

// the status of a command that stopped on a signal: 130 after Ctrl-C, 143 after SIGTERM
int status_after(int code) {
    if (code == core::exit_interrupted && core::pending_signal().load() == SIGTERM) return core::exit_terminated;
    return code;
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"neuroloop: closed-loop neurorobotics — a spiking brain and a simulated body in lockstep"};
    cli.set_version_flag("--version", std::string("neuroloop ") + NEUROLOOP_VERSION);
    cli.require_subcommand(1);

    run_args r;
    r.argv.assign(argv, argv + argc);
    auto* run = cli.add_subcommand("run", "run a scenario and write its run directory");
    run->add_option("scene", r.scene, "scenario file (YAML)")->required();
    run->add_option("--out", r.out, "run directory (default runs/<scene>-<UTC time>)")->check(folder_check);
    run->add_option("--duration-s", r.duration_s, "simulated seconds (overrides the scenario)")->check(duration_check);
    run->add_option("--seed", r.seed, "random seed (overrides the scenario)")->check(seed_check);
    run->add_option("--set", r.set, "override scene keys, a YAML map: '{brain_scale: 1, world.physics.erp: 0.3}'");
    run->add_option("--threads", r.threads, "threads (default: the hardware threads)")->check(CLI::Range(1, 256));
    run->add_flag("--realtime", r.realtime, "pace steps to the wall clock and count deadline misses");
    run->add_flag("--no-video", r.no_video, "do not render video.mp4");
    run->add_flag("--overwrite", r.overwrite, "--out may hold an earlier run: delete what it wrote first (nothing else)");
    run->add_option("--serve", r.serve,
                    "watch and drive the trial in a web page served at [HOST:]PORT while it runs (host 127.0.0.1 unless named; port 0: any free one); "
                    "the address printed carries the token the page needs");
    run->add_flag("--ros2", r.ros2, "publish the trial's clock, joint states and /tf as ROS 2 topics and take joint commands (the scene's ros2: section, or its defaults)");
    run->add_flag("--serve-remote", r.serve_remote, "let --serve listen on an address other machines reach (its controls and cameras then are theirs too, with the token)");
    run->add_option("--camera", r.camera,
                    "feed a video file, a camera device (a number) or `browser` (the live page's webcam, with --serve) to the robot's camera instead of "
                    "rendering it; NAME=SOURCE picks the camera");
    run->add_option("--export", r.exports, "also write the run in the field's formats: nwb (run.nwb), sonata (spikes.h5); comma-separated or repeated")
        ->delimiter(',')
        ->check(CLI::IsMember({"nwb", "sonata"}));

    std::vector<std::string> scenes;
    auto* check = cli.add_subcommand("check", "validate scenarios without running them");
    check->add_option("scenes", scenes, "scenario files")->required();
    bool wiring = false;
    check->add_flag("--wiring", wiring, "also print each channel with its writer, readers and rate");

    bench_args b;
    auto* bench = cli.add_subcommand("bench", "run the benchmark scenarios and compare with the baseline");
    bench->add_option("--baseline", b.baseline, "baseline file listing the benchmarks");
    bench->add_option("--json", b.json_out, "also write the results as JSON to this file");
    bench->add_option("--repeats", b.repeats, "runs per benchmark; the median and the spread are reported")->check(CLI::Range(1, 50));
    bench->add_flag("--update-baseline", b.update_baseline, "store this run's cost ratios as the baseline and its steps/s as this machine's record");
    bench->add_option("--machines", b.machines, "folder of the per-machine records (default: machines/ beside the baseline)");
    bench->add_option("--history", b.history, "append this run's JSON, with commit and date, as one line to this file");
    bench->add_option("--filter", b.filter, "run only the entries whose name contains this text");
    bench->add_flag("--quick", b.quick, "the scene entries at their own size only: no scaled or full-scale brains, sensing or pipeline");
    bench->add_flag("!--no-sensing", b.sensing, "skip the camera, Gabor and DVS measurements");
    bench->add_flag("!--no-scenes", b.scenes, "skip the scenario benchmarks");
    bench->add_flag("!--no-pipeline", b.pipeline, "skip the seed scenes filmed at 1 and 2 threads");

    std::string info_name;
    auto* info = cli.add_subcommand("info", "version and what is registered by name; with NAME, a neuron model's parameters, units, defaults and state variables");
    info->add_option("name", info_name, "a neuron model (or any registered name)");

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = cli.exit(e);
        return code == 0 ? 0 : 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    // a file-size limit (ulimit -f) would kill the process mid-row; ignored, the write fails with
    // EFBIG and the run ends as on a full disk: exit 1, whole rows, summary.json "failed"
    std::signal(SIGXFSZ, SIG_IGN);
    auto& ranks = core::ranks::world();
    if (launched_without_mpi(ranks)) return 2;
    r.threads = r.threads ? usable_threads(r.threads) : core::usable_cores();
    if (ranks.several()) {
        // only a run is spread over ranks; any other command is rank 0's alone
        const int code = *run ? run_on_ranks(r, interrupted) : ranks.rank() > 0 ? 0 : -1;
        if (code >= 0) {
            ranks.finish();
            return status_after(code);
        }
    }
    if (*run) return status_after(run_command(r, interrupted));
    if (*check) return status_after(check_command(scenes, wiring, interrupted));
    if (*bench) return status_after(bench_command(b, interrupted));
    return info_command(info_name);
}

}  // namespace neuroloop::app
