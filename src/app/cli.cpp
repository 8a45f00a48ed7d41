#include "neuroloop/app/cli.hpp"

#include <csignal>

#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace neuroloop::app {

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted.store(true); }
}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{"neuroloop: closed-loop neurorobotics — a spiking brain and a simulated body in lockstep"};
    cli.set_version_flag("--version", std::string("neuroloop ") + NEUROLOOP_VERSION);
    cli.require_subcommand(1);

    run_args r;
    auto* run = cli.add_subcommand("run", "run a scenario and write its run directory");
    run->add_option("scene", r.scene, "scenario file (YAML)")->required();
    run->add_option("--out", r.out, "run directory (default runs/<scene>-<UTC time>)");
    run->add_option("--duration-s", r.duration_s, "simulated seconds (overrides the scenario)")->check(CLI::PositiveNumber);
    run->add_option("--seed", r.seed, "random seed (overrides the scenario)");
    run->add_option("--threads", r.threads, "worker threads")->check(CLI::Range(1, 256));
    run->add_flag("--realtime", r.realtime, "pace steps to the wall clock and count deadline misses");
    run->add_flag("--no-video", r.no_video, "do not render video.mp4");
    run->add_option("--camera", r.camera,
                    "feed a video file or camera device (a number) to the robot's camera instead of rendering it; NAME=SOURCE picks the camera");

    std::vector<std::string> scenes;
    auto* check = cli.add_subcommand("check", "validate scenarios without running them");
    check->add_option("scenes", scenes, "scenario files")->required();

    bench_args b;
    auto* bench = cli.add_subcommand("bench", "run the benchmark scenarios and compare with the baseline");
    bench->add_option("--baseline", b.baseline, "baseline file listing the benchmarks");
    bench->add_option("--json", b.json_out, "also write the results as JSON to this file");
    bench->add_option("--repeats", b.repeats, "runs per benchmark; the median is reported")->check(CLI::Range(1, 50));
    bench->add_flag("--update-baseline", b.update_baseline, "store this run's medians as the new baseline");
    bench->add_flag("!--no-sensing", b.sensing, "skip the camera, Gabor and DVS measurements");
    bench->add_flag("!--no-scenes", b.scenes, "skip the scenario benchmarks");

    cli.add_subcommand("info", "version, neuron models, transfer functions, world objects");

    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = cli.exit(e);
        return code == 0 ? 0 : 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (*run) return run_command(r, interrupted);
    if (*check) return check_command(scenes);
    if (*bench) return bench_command(b, interrupted);
    return info_command();
}

}  // namespace neuroloop::app
    r.argv.assign(argv, argv + argc);
    run->add_flag("--overwrite", r.overwrite, "--out may hold an earlier run: delete what it wrote first (nothing else)");
