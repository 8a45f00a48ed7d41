// `neuroloop bench`: runs each benchmark entry of the baseline file `repeats` times and reports
// medians with their spread. The verdict rests on cost ratios against references timed in the
// same run (a bare loop of the same brain, the time inside ODE), which hold on any machine; the
// absolute steps/s are compared only with this machine's own record (bench/machines/<id>.json),
// and a machine without one starts its record with --update-baseline instead of failing.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench_entry.hpp"
#include "bench_history.hpp"
#include "bench_machine.hpp"
#include "bench_pipeline.hpp"
#include "bench_stats.hpp"
#include "commands.hpp"
#include "neuroloop/core/error.hpp"
#include "neuroloop/io/output_file.hpp"
#include "sensing_bench.hpp"

namespace neuroloop::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string joined(const std::vector<std::string>& parts) {
    std::string s;
    for (const auto& p : parts) s += (s.empty() ? "" : "; ") + p;
    return s;
}

/// Compares result `r` with entry `b`'s ratio baseline and this machine's record of it (null:
/// none), filling in the baselines, the changes and "regression"; returns the verdict text.
std::string judge(json& r, const json& b, const json* machine, double tolerance) {
    std::vector<std::string> bad, notes;
    const double cost = r["cost_ratio"].get<double>(), base_cost = b.value("cost_ratio", 0.0);
    if (cost > 0 && base_cost > 0) {
        const double worse = cost / base_cost - 1;  // a higher cost ratio is slower
        r["baseline_cost_ratio"] = base_cost;
        r["cost_ratio_change"] = worse;
        if (regressed(worse, tolerance, r["cost_ratio_spread"].get<double>())) bad.push_back(fmt::format("ratio {:+.0f}%", 100 * worse));
    } else if (cost > 0) {
        notes.push_back("no ratio baseline");
    }
    if (machine) {
        const double base = machine->value("steps_per_s", 0.0), worse = 1 - r["steps_per_s"].get<double>() / base;
        r["machine_steps_per_s"] = base;
        r["steps_per_s_change"] = -worse;
        if (base > 0 && regressed(worse, tolerance, r["steps_per_s_spread"].get<double>()))
            bad.push_back(fmt::format("steps/s {:+.0f}% on this machine", -100 * worse));
    } else {
        notes.push_back("no baseline (new machine)");
    }
    r["regression"] = !bad.empty();
    std::string verdict = bad.empty() ? "ok" : "REGRESSION: " + joined(bad);
    return notes.empty() ? verdict : verdict + " (" + joined(notes) + ")";
}

std::string or_dash(double x, const char* format) { return x > 0 ? fmt::format(fmt::runtime(format), x) : "-"; }

bool selected(const bench_args& a, const json& b) {
    if (a.quick && (b.value("scale", 1) > 1 || b.value("slow", false))) return false;
    return a.filter.empty() || b.at("name").get<std::string>().find(a.filter) != std::string::npos;
}

json scene_table(json& baseline, const fs::path& base_dir, const json& record, const bench_args& a, double tolerance, bool& regression,
                 const std::atomic<bool>& interrupt) {
    json results = json::array();
    fmt::print("{:<22} {:>3} {:>9} {:>5} {:>9} {:>9} {:>8} {:>7} {:>5} {:>6} {:<15} {:>9} {:>7} {:>5}  {}\n", "benchmark", "r×t", "steps/s", "±", "ns/neuron",
               "ns/event", "RT", "ratio", "±", "base", "ratio against", "machine", "build s", "B/syn", "verdict");
    for (auto& b : baseline.at("benchmarks")) {
        if (interrupt.load()) break;
        if (!selected(a, b)) continue;
        json r = run_entry(b, base_dir, a.repeats, interrupt);
        const std::string name = r["name"];
        const json* mine = record.contains("benchmarks") && record["benchmarks"].contains(name) ? &record["benchmarks"][name] : nullptr;
        const std::string verdict = judge(r, b, mine, tolerance);
        regression |= r["regression"].get<bool>();
        fmt::print("{:<22} {:>3} {:>9.0f} {:>4.0f}% {:>9} {:>9} {:>8.2f} {:>7} {:>4.0f}% {:>6} {:<15} {:>9} {:>7} {:>5}  {}\n", name,
                   fmt::format("{}×{}", r["ranks"].get<int>(), r["threads"].get<int>()),
                   r["steps_per_s"].get<double>(), 100 * r["steps_per_s_spread"].get<double>(), or_dash(r["ns_per_neuron_update"], "{:.2f}"),
                   or_dash(r["ns_per_synaptic_event"], "{:.2f}"), r["real_time_factor"].get<double>(), or_dash(r["cost_ratio"], "{:.3f}x"),
                   100 * r["cost_ratio_spread"].get<double>(), or_dash(b.value("cost_ratio", 0.0), "{:.3f}"), r["reference"].get<std::string>(),
                   or_dash(mine ? mine->value("steps_per_s", 0.0) : 0.0, "{:.0f}"), or_dash(r["build_s"], "{:.3f}"),
                   or_dash(r["bytes_per_synapse"], "{:.1f}"), verdict);
        results.push_back(r);
    }
    return results;
}

json sensing_table(const bench_args& a) {
    json sensing = json::array();
    fmt::print("\n{:<22} {:>14} {:>14} {:>9}  {}\n", "sensing", "NeuroLoop", "reference", "ratio", "reference is");
    for (const auto& f : measure_sensing(0.5, static_cast<int>(a.repeats))) {
        // time per frame, NeuroLoop's over the reference's: the cost of its layer
        const double ratio = f.reference > 0 && f.unit == "frames/s" ? f.reference / f.value : 0;
        fmt::print("{:<22} {:>14.0f} {:>14.0f} {:>9}  {} ({})\n", f.name, f.value, f.reference, ratio > 0 ? fmt::format("{:.2f}x", ratio) : "-",
                   f.reference_name, f.unit);
        sensing.push_back({{"name", f.name}, {"unit", f.unit}, {"value", f.value}, {"reference", f.reference},
                           {"reference_is", f.reference_name}, {"cost_ratio", ratio}});
    }
    return sensing;
}

json camera_table(const bench_args& a, const fs::path& base_dir) {
    // each seed scene's cameras through the loop's path, beside bare OSMesa drawing the same frames
    std::vector<std::string> scenes;
    for (const char* s : {"vnr_dog", "snake_pursuit", "snake_headturn", "snake_slither", "snake_pole", "dog_motions"})
        scenes.push_back((base_dir / "../scenes" / (std::string(s) + ".yaml")).lexically_normal().string());
    // the camera path is the renderer thread's time (drawing and conversion) for the scene's
    // frames; the hand-over to that thread is shown apart: in a trial it overlaps the world's
    // physics, here nothing does
    json cameras = json::array();
    fmt::print("\n{:<16} {:>7} {:>10} {:>10} {:>7} {:>14}  {}\n", "cameras, 2 s", "frames", "path ms", "bare ms", "ratio", "hand-over µs", "cameras");
    for (const auto& f : measure_cameras(scenes, 2.0, static_cast<int>(a.repeats))) {
        const std::string name = fs::path(f.scene).stem().string();
        const double ratio = f.path_s / f.bare_s, handover_us = 1e6 * (f.handed_s - f.path_s) / static_cast<double>(f.frames);
        fmt::print("{:<16} {:>7} {:>10.1f} {:>10.1f} {:>6.2f}x {:>13.0f}  {}\n", name, f.frames, 1e3 * f.path_s, 1e3 * f.bare_s, ratio, handover_us, f.cameras);
        cameras.push_back({{"scene", name}, {"cameras", f.cameras}, {"frames", f.frames}, {"path_s", f.path_s}, {"bare_s", f.bare_s},
                           {"handed_over_s", f.handed_s}, {"cost_ratio", ratio}});
    }
    return cameras;
}

/// The ratio baselines into `baseline`, and this machine's steps/s into its record.
void update_baselines(json& baseline, json& record, const json& results, const machine_fingerprint& m) {
    record["fingerprint"] = m.to_json();
    for (const auto& r : results) {
        for (auto& b : baseline.at("benchmarks")) {
            if (b.at("name") != r.at("name")) continue;
            b.erase("steps_per_s");  // absolute figures live in the machine records
            if (r["cost_ratio"].get<double>() > 0) b["cost_ratio"] = r["cost_ratio"];
        }
        record["benchmarks"][r["name"].get<std::string>()] = {
            {"steps_per_s", r["steps_per_s"]}, {"spread", r["steps_per_s_spread"]}, {"ns_per_synaptic_event", r["ns_per_synaptic_event"]}};
    }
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
        const double tolerance = baseline.value("tolerance", 0.3);
        const fs::path base_dir = fs::path(a.baseline).parent_path();
        const fs::path machines = a.machines.empty() ? base_dir / "machines" : fs::path(a.machines);
        const machine_fingerprint m = this_machine();
        json record = read_machine_record(machines, m).value_or(json::object());
        fmt::print("machine {}: {}, {} hardware threads, {}; {}\n\n", m.id(), m.cpu, m.cores, m.compiler,
                   record.empty() ? "no baseline (new machine): steps/s are not judged" : "steps/s judged against its record");
        bool regression = false;
        const json results = a.scenes ? scene_table(baseline, base_dir, record, a, tolerance, regression, interrupt) : json::array();
        const bool sensing_too = a.sensing && !a.quick;
        const json sensing = sensing_too && !interrupt.load() ? sensing_table(a) : json::array();
        const json cameras = sensing_too && !interrupt.load() ? camera_table(a, base_dir) : json::array();
        const json pipeline = a.pipeline && !a.quick && !interrupt.load() ? pipeline_benchmarks(baseline, base_dir, a.repeats, interrupt) : json::array();
        const json out = {{"machine", m.to_json()}, {"machine_record", !record.empty()}, {"tolerance", tolerance}, {"results", results},
                          {"sensing", sensing}, {"cameras", cameras}, {"pipeline", pipeline}, {"regression", regression}};
        fmt::print("{}\n", out.dump(2));
        if (!a.json_out.empty()) io::write_file(a.json_out, out.dump(2) + "\n");
        if (!a.history.empty()) append_history(a.history, out, base_dir, m.to_json());
        if (a.update_baseline) {
            update_baselines(baseline, record, results, m);
            io::write_file(a.baseline, baseline.dump(2) + "\n");
            fs::create_directories(machines);
            io::write_file(machine_record_path(machines, m).string(), record.dump(2) + "\n");
            fmt::print("wrote {} and {}\n", a.baseline, machine_record_path(machines, m).string());
        }
        for (const auto& r : results)
            if (r["regression"].get<bool>()) fmt::print(stderr, "REGRESSION: {}\n", r["name"].get<std::string>());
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
