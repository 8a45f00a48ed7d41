// `neuroloop bench`: runs each benchmark scenario of the baseline file `repeats` times, reports
// medians of steps/s, neuron updates/s, synaptic events/s and the real-time factor, and flags a
// regression where steps/s fall below (1 − tolerance) × baseline. For scenes with physics it also
// reports world/ODE: the world's wall time over the time inside ODE itself, measured in the same run.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench_pipeline.hpp"
#include "median.hpp"
#include "commands.hpp"
#include "neuroloop/core/error.hpp"
#include "neuroloop/io/output_file.hpp"
#include "sensing_bench.hpp"
#include "neuroloop/loop/trial.hpp"

namespace neuroloop::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json run_benchmark(const json& b, const fs::path& base_dir, std::size_t repeats, const std::atomic<bool>& interrupt) {
    const std::string scene = (base_dir / b.at("scene").get<std::string>()).lexically_normal().string();
    const auto spec = scenario::read_scenario(scene);
    std::vector<double> steps, updates, events, rtf, wall, layer;
    for (std::size_t k = 0; k < repeats && !interrupt.load(); ++k) {
        loop::run_options o;
        o.out_dir = (fs::temp_directory_path() / fmt::format("neuroloop-bench-{}-{}", ::getpid(), k)).string();
        o.duration_s = b.value("duration_s", 1.0);
        o.threads = b.value("threads", 1);
        o.video = false;
        o.interrupt = &interrupt;
        loop::trial t(spec, o);
        t.run();
        std::ifstream in(o.out_dir + "/summary.json");
        const json s = json::parse(in);
        const double w = s.at("run_wall_s").get<double>();
        steps.push_back(s.at("steps_per_s").get<double>());
        updates.push_back(s.at("neuron_updates").get<double>() / w);
        events.push_back(s.at("synaptic_events").get<double>() / w);
        rtf.push_back(s.at("real_time_factor").get<double>());
        wall.push_back(w);
        const auto& c = s.at("component_s");
        if (c.at("world_ode").get<double>() > 0) layer.push_back(c.at("world").get<double>() / c.at("world_ode").get<double>());
        fs::remove_all(o.out_dir);
    }
    return {{"name", b.at("name")}, {"scene", b.at("scene")}, {"threads", b.value("threads", 1)},
            {"duration_s", b.value("duration_s", 1.0)}, {"repeats", steps.size()},
            {"steps_per_s", median(steps)}, {"neuron_updates_per_s", median(updates)},
            {"synaptic_events_per_s", median(events)}, {"real_time_factor", median(rtf)}, {"run_wall_s", median(wall)},
            {"world_over_ode", median(layer)}};
}

}  // namespace

int bench_command(const bench_args& a, const std::atomic<bool>& interrupt) {
    json baseline;
    try {
        std::ifstream in(a.baseline);
        if (!in) throw core::input_error({a.baseline}, "baseline file not found", "bench/baseline.json or --baseline FILE");
        try {
            baseline = json::parse(in);
        } catch (const json::parse_error& e) {
            throw core::input_error({a.baseline}, std::string("invalid JSON: ") + e.what(), "a JSON baseline file");
        }
        const double tolerance = baseline.value("tolerance", 0.25);
        const fs::path base_dir = fs::path(a.baseline).parent_path();
        json results = json::array();
        bool regression = false;
        fmt::print("{:<22} {:>7} {:>12} {:>16} {:>16} {:>10} {:>9} {:>12}  {}\n", "benchmark", "threads", "steps/s", "neuron upd/s",
                   "syn events/s", "RT factor", "world/ODE", "baseline", "verdict");
        for (auto& b : baseline.at("benchmarks")) {
            if (!a.scenes) break;
            json r = run_benchmark(b, base_dir, a.repeats, interrupt);
            const double base = b.value("steps_per_s", 0.0);
            const double ratio = base > 0 ? r["steps_per_s"].get<double>() / base : 0.0;
            const bool slow = base > 0 && ratio < 1 - tolerance;
            regression |= slow;
            r["baseline_steps_per_s"] = base;
            r["ratio_to_baseline"] = ratio;
            r["regression"] = slow;
            const double layer = r["world_over_ode"].get<double>();
            fmt::print("{:<22} {:>7} {:>12.0f} {:>16.3e} {:>16.3e} {:>10.2f} {:>9} {:>12.0f}  {}\n", r["name"].get<std::string>(),
                       r["threads"].get<int>(), r["steps_per_s"].get<double>(), r["neuron_updates_per_s"].get<double>(),
                       r["synaptic_events_per_s"].get<double>(), r["real_time_factor"].get<double>(),
                       layer > 0 ? fmt::format("{:.3f}x", layer) : "-", base,
                       base <= 0 ? "no baseline" : slow ? fmt::format("REGRESSION ({:.2f}x)", ratio) : fmt::format("ok ({:.2f}x)", ratio));
            if (a.update_baseline) b["steps_per_s"] = r["steps_per_s"];
            results.push_back(r);
        }
        json sensing = json::array();
        if (a.sensing && !interrupt.load()) {
            fmt::print("\n{:<22} {:>14} {:>14} {:>9}  {}\n", "sensing", "NeuroLoop", "reference", "ratio", "reference is");
            for (const auto& f : measure_sensing(0.5, static_cast<int>(a.repeats))) {
                // time per frame, NeuroLoop's over the reference's: the cost of its layer
                const double ratio = f.reference > 0 && f.unit == "frames/s" ? f.reference / f.value : 0;
                fmt::print("{:<22} {:>14.0f} {:>14.0f} {:>9}  {} ({})\n", f.name, f.value, f.reference, ratio > 0 ? fmt::format("{:.2f}x", ratio) : "-",
                           f.reference_name, f.unit);
                sensing.push_back({{"name", f.name}, {"unit", f.unit}, {"value", f.value}, {"reference", f.reference},
                                   {"reference_is", f.reference_name}, {"cost_ratio", ratio}});
            }
        }
        json cameras = json::array();
        if (a.sensing && !interrupt.load()) {
            // each seed scene's cameras through the loop's path, beside bare OSMesa drawing the same frames
            std::vector<std::string> scenes;
            for (const char* s : {"vnr_dog", "snake_pursuit", "snake_headturn", "snake_slither", "snake_pole", "dog_motions"})
                scenes.push_back((base_dir / "../scenes" / (std::string(s) + ".yaml")).lexically_normal().string());
            // the camera path is the renderer thread's time (drawing and conversion) for the
            // scene's frames; the hand-over to that thread is shown apart: in a trial it overlaps
            // the world's physics, here nothing does
            fmt::print("\n{:<16} {:>7} {:>10} {:>10} {:>7} {:>14}  {}\n", "cameras, 2 s", "frames", "path ms", "bare ms", "ratio", "hand-over µs", "cameras");
            for (const auto& f : measure_cameras(scenes, 2.0, static_cast<int>(a.repeats))) {
                const std::string name = fs::path(f.scene).stem().string();
                const double ratio = f.path_s / f.bare_s, handover_us = 1e6 * (f.handed_s - f.path_s) / static_cast<double>(f.frames);
                fmt::print("{:<16} {:>7} {:>10.1f} {:>10.1f} {:>6.2f}x {:>13.0f}  {}\n", name, f.frames, 1e3 * f.path_s, 1e3 * f.bare_s, ratio, handover_us, f.cameras);
                cameras.push_back({{"scene", name}, {"cameras", f.cameras}, {"frames", f.frames}, {"path_s", f.path_s}, {"bare_s", f.bare_s},
                                   {"handed_over_s", f.handed_s}, {"cost_ratio", ratio}});
            }
        }
        const json pipeline = a.pipeline && !interrupt.load() ? pipeline_benchmarks(baseline, base_dir, a.repeats, interrupt) : json::array();
        const json out = {{"tolerance", tolerance}, {"results", results}, {"sensing", sensing}, {"cameras", cameras}, {"pipeline", pipeline}, {"regression", regression}};
        fmt::print("{}\n", out.dump(2));
        if (!a.json_out.empty()) io::write_file(a.json_out, out.dump(2) + "\n");
        if (a.update_baseline) io::write_file(a.baseline, baseline.dump(2) + "\n");
        return regression && !a.update_baseline ? 1 : 0;
    } catch (const core::input_error& e) {
        fmt::print(stderr, "{}\n", e.what());
        return core::exit_bad_input;
    } catch (const json::exception& e) {
        fmt::print(stderr, "{}: {}\n", a.baseline, e.what());
        return core::exit_bad_input;
    }
}

}  // namespace neuroloop::app
