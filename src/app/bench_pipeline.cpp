// What is measured, per seed scene (medians over the repeats):
//   rtf_video_1, rtf_video_2   real-time factor, filmed, at 1 and 2 threads; their ratio is what
//                              the second thread buys
//   floor_s                    the busiest thread's time at 2 threads, filmed: the loop thread
//                              (the world and every serial stage after it), the brain's, either
//                              renderer's (the sensors' with their reading) or the encoder's — a
//                              pipeline cannot beat it; wall / floor is its overhead
//   wall_over_physics          unfilmed at 2 threads, wall time over the world stage's own time:
//                              physics is then the floor
//   cpu_1, cpu_2               the CPU seconds all threads used, filmed, at 1 and 2 threads: what
//                              the second thread adds in work (handing over, sharing caches)
//   work_floor_s               cpu_2 over the cores: no schedule of that work is faster, so where it
//                              exceeds 1.25 floor_s the wall/floor target cannot be met by
//                              scheduling, only by doing less work
#include "bench_pipeline.hpp"
#include "median.hpp"

#include <algorithm>
#include <fstream>

#include <unistd.h>

#include <fmt/format.h>

#include "neuroloop/core/thread_roles.hpp"
#include "neuroloop/core/thread_team.hpp"
#include "neuroloop/loop/trial.hpp"

namespace neuroloop::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json run_once(const scenario::scenario_spec& spec, double duration_s, std::size_t threads, bool video) {
    loop::run_options o;
    o.out_dir = (fs::temp_directory_path() / fmt::format("neuroloop-pipeline-{}", ::getpid())).string();
    o.overwrite = true;
    o.duration_s = duration_s;
    o.threads = threads;
    o.video = video;
    loop::trial(spec, o).run();
    std::ifstream in(o.out_dir + "/summary.json");
    json s = json::parse(in);
    fs::remove_all(o.out_dir);
    return s;
}

/// The busiest thread's wall seconds in a run at 2 or more threads.
double floor_s(const json& summary) {
    const auto& c = summary.at("component_s");
    const auto x = [&](const char* k) { return c.at(k).get<double>(); };
    // the brain may advance on the loop thread or beside it (brain_placement.hpp): leaving it out
    // of the loop thread keeps this a floor either way
    const double loop_thread = x("world") + x("take") + x("sense") + x("record") + x("transfer") + x("motor") + x("video");
    // the sensors read their frames on the thread that drew them
    return std::max({loop_thread, x("brain"), x("render_sensors") + x("sense_read"), x("render_filmed"), x("encode")});
}

}  // namespace

json pipeline_benchmarks(const json& baseline, const fs::path& base_dir, std::size_t repeats, const std::atomic<bool>& interrupt) {
    json results = json::array();
    if (!baseline.contains("pipeline")) return results;
    const auto& p = baseline.at("pipeline");
    const double duration_s = p.value("duration_s", 5.0);
    const double cores = static_cast<double>(std::min<std::size_t>(2, core::usable_cores()));
    fmt::print("\n{:<16} {:>9} {:>9} {:>8} {:>9} {:>10} {:>9} {:>8} {:>8} {:>8}  {}\n", fmt::format("pipeline, {} s", duration_s), "RTF 1 th", "RTF 2 th",
               "2 vs 1", "floor s", "wall/floor", "wall/phys", "cpu 1 s", "cpu 2 s", "work/2 s", "verdict (filmed at 2 threads)");
    for (const auto& entry : p.at("scenes")) {
        if (interrupt.load()) break;
        const std::string scene = (base_dir / entry.at("scene").get<std::string>()).lexically_normal().string();
        const auto spec = scenario::read_scenario(scene);
        std::vector<double> rtf1, rtf2, floor, wall_over_floor, wall_over_physics, cpu1, cpu2;
        for (std::size_t k = 0; k < repeats && !interrupt.load(); ++k) {
            const json one = run_once(spec, duration_s, 1, true);
            rtf1.push_back(one.at("real_time_factor").get<double>());
            cpu1.push_back(one.at("run_cpu_s").get<double>());
            const json two = run_once(spec, duration_s, 2, true);
            rtf2.push_back(two.at("real_time_factor").get<double>());
            cpu2.push_back(two.at("run_cpu_s").get<double>());
            floor.push_back(floor_s(two));
            wall_over_floor.push_back(two.at("run_wall_s").get<double>() / floor.back());
            const json bare = run_once(spec, duration_s, 2, false);
            wall_over_physics.push_back(bare.at("run_wall_s").get<double>() / bare.at("component_s").at("world").get<double>());
        }
        const double target = entry.value("rtf_video_2", p.value("rtf_video_2", 3.0));
        const json r = {{"scene", spec.name}, {"duration_s", duration_s}, {"repeats", rtf1.size()},
                        {"rtf_video_1", median(rtf1)}, {"rtf_video_2", median(rtf2)}, {"speedup_2_over_1", median(rtf2) / median(rtf1)},
                        {"floor_s", median(floor)}, {"wall_over_floor", median(wall_over_floor)},
                        {"wall_over_physics", median(wall_over_physics)}, {"cpu_1", median(cpu1)}, {"cpu_2", median(cpu2)},
                        {"work_floor_s", median(cpu2) / cores}, {"rtf_target", target}};
        std::vector<std::string> missed;
        if (r["rtf_video_2"].get<double>() < target) missed.push_back(fmt::format("RTF < {}", target));
        if (r["speedup_2_over_1"].get<double>() < p.value("speedup", 1.4)) missed.push_back(fmt::format("2 vs 1 < {}", p.value("speedup", 1.4)));
        const double over_floor = p.value("wall_over_floor", 1.25);
        if (r["wall_over_floor"].get<double>() > over_floor)
            missed.push_back(fmt::format("wall/floor > {}{}", over_floor,
                                         r["work_floor_s"].get<double>() > over_floor * r["floor_s"].get<double>() ? " (its work alone needs more on 2 cores)" : ""));
        if (r["wall_over_physics"].get<double>() > p.value("wall_over_physics", 1.15)) missed.push_back(fmt::format("wall/phys > {}", p.value("wall_over_physics", 1.15)));
        std::string verdict = "ok";
        if (!missed.empty()) {
            verdict = "missed:";
            for (const auto& m : missed) verdict += " " + m + ";";
            verdict.pop_back();
        }
        fmt::print("{:<16} {:>9.2f} {:>9.2f} {:>7.2f}x {:>9.2f} {:>9.2f}x {:>8.2f}x {:>8.2f} {:>8.2f} {:>8.2f}  {}\n", spec.name, r["rtf_video_1"].get<double>(),
                   r["rtf_video_2"].get<double>(), r["speedup_2_over_1"].get<double>(), r["floor_s"].get<double>(), r["wall_over_floor"].get<double>(),
                   r["wall_over_physics"].get<double>(), r["cpu_1"].get<double>(), r["cpu_2"].get<double>(), r["work_floor_s"].get<double>(), verdict);
        json out = r;
        out["target_met"] = missed.empty();
        out["sensor_renderer"] = core::prompt_threads_scheduling();
        results.push_back(out);
    }
    // without the right to real-time scheduling the sensors' frames wait longer for a core
    // (thread_roles.hpp): say how the numbers were measured
    fmt::print("the sensors' renderer ran as {}\n", core::prompt_threads_scheduling());
    return results;
}

}  // namespace neuroloop::app
