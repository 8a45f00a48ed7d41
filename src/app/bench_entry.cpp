#include "bench_entry.hpp"

#include <fstream>
#include <memory>

#include <unistd.h>

#include <fmt/format.h>

#include "bench_stats.hpp"
#include "brain_reference.hpp"
#include "neuroloop/core/error.hpp"
#include "neuroloop/loop/trial.hpp"

namespace neuroloop::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void scale_brain(brain::brain_spec& brain, std::size_t k, const std::string& scene) {
    if (k == 1) return;
    for (auto& p : brain.populations) p.size *= k;
    for (auto& p : brain.projections) {
        if (p.rule == brain::connect_rule::fixed_probability)
            p.probability /= static_cast<double>(k);
        else if (p.rule != brain::connect_rule::fixed_indegree)
            throw core::input_error({scene}, fmt::format("projection {} cannot be scaled keeping its in-degree", p.name),
                                    "fixed_probability or fixed_indegree projections for a scaled benchmark");
    }
}

json run_once(const scenario::scenario_spec& spec, double duration_s, std::size_t threads, const std::atomic<bool>& interrupt) {
    loop::run_options o;
    o.out_dir = (fs::temp_directory_path() / fmt::format("neuroloop-bench-{}", ::getpid())).string();
    o.overwrite = true;
    o.duration_s = duration_s;
    o.threads = threads;
    o.video = false;
    o.interrupt = &interrupt;
    loop::trial(spec, o).run();
    std::ifstream in(o.out_dir + "/summary.json");
    json s = json::parse(in);
    fs::remove_all(o.out_dir);
    return s;
}

}  // namespace

json run_entry(const json& b, const fs::path& base_dir, std::size_t repeats, const std::atomic<bool>& interrupt) {
    const std::string scene = (base_dir / b.at("scene").get<std::string>()).lexically_normal().string();
    auto spec = scenario::read_scenario(scene);
    const auto scale = b.value("scale", std::size_t{1});
    scale_brain(spec.brain, scale, scene);
    const double duration_s = b.value("duration_s", 1.0);
    const auto threads = b.value("threads", std::size_t{1});

    std::vector<double> steps, ns_update, ns_event, rtf, wall, ratio, ref_ns_event;
    double events = 0, ref_events = 0;
    std::string reference = "none";
    std::unique_ptr<brain_reference> bare;  // built after the first run shows the scene has no physics
    for (std::size_t k = 0; k < repeats && !interrupt.load(); ++k) {
        const json s = run_once(spec, duration_s, threads, interrupt);
        const double w = s.at("run_wall_s").get<double>();
        events = s.at("synaptic_events").get<double>();
        steps.push_back(s.at("steps_per_s").get<double>());
        const double updates = s.at("neuron_updates").get<double>();
        ns_update.push_back(updates > 0 ? 1e9 * w / updates : 0);
        ns_event.push_back(events > 0 ? 1e9 * w / events : 0);
        rtf.push_back(s.at("real_time_factor").get<double>());
        wall.push_back(w);
        const auto& c = s.at("component_s");
        if (c.at("world_ode").get<double>() > 0) {
            // the world's wall time over the time inside ODE itself: what the world layer adds
            reference = "ODE stepping";
            ratio.push_back(c.at("world").get<double>() / c.at("world_ode").get<double>());
            continue;
        }
        if (!bare) {
            bare = std::make_unique<brain_reference>(spec.brain, brain::build_brain(spec.brain, spec.seed));
            if (bare->unsupported().empty()) reference = "bare brain loop";
        }
        if (!bare->unsupported().empty()) continue;
        // timed right after the entry's run, so both see the machine in the same state
        const reference_run r = bare->run(duration_s, threads);
        ref_events = static_cast<double>(r.synaptic_events);
        ratio.push_back(w / r.wall_s);
        ref_ns_event.push_back(r.synaptic_events > 0 ? 1e9 * r.wall_s / ref_events : 0);
    }
    const measured sps = measure(steps), cost = measure(ratio);
    json out = {{"name", b.at("name")}, {"scene", b.at("scene")}, {"threads", threads}, {"scale", scale},
                {"duration_s", duration_s}, {"repeats", steps.size()},
                {"steps_per_s", sps.median}, {"steps_per_s_spread", sps.spread},
                {"ns_per_neuron_update", median(ns_update)}, {"ns_per_synaptic_event", median(ns_event)},
                {"synaptic_events", events}, {"real_time_factor", median(rtf)}, {"run_wall_s", median(wall)},
                {"reference", reference}, {"cost_ratio", cost.median}, {"cost_ratio_spread", cost.spread}};
    if (reference == "bare brain loop") {
        out["reference_ns_per_synaptic_event"] = median(ref_ns_event);
        out["reference_synaptic_events"] = ref_events;
    }
    if (bare && !bare->unsupported().empty()) out["reference_missing"] = bare->unsupported();
    return out;
}

}  // namespace neuroloop::app
