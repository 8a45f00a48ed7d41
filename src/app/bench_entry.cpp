#include "bench_entry.hpp"

#include <cstdlib>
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

std::string shell_quoted(const std::string& s) {
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

json read_summary(const std::string& out_dir) {
    std::ifstream in(out_dir + "/summary.json");
    json s = json::parse(in);
    fs::remove_all(out_dir);
    return s;
}

// an entry on several ranks: this very binary under mpirun, on this machine (loopback), the
// ranks' threads left unbound so that each rank's workers may spread over the cores
json run_on_ranks(const std::string& scene, const std::string& set, std::size_t ranks, double duration_s, std::size_t threads) {
    const std::string out = (fs::temp_directory_path() / fmt::format("neuroloop-bench-{}", ::getpid())).string();
    const std::string line = fmt::format("mpirun {} -np {} --bind-to none --mca btl self,vader {} run {} --out {} {} --overwrite --duration-s {} --threads {} --no-video > /dev/null",
                                         ::geteuid() == 0 ? "--allow-run-as-root" : "", ranks, fs::read_symlink("/proc/self/exe").string(), shell_quoted(scene),
                                         shell_quoted(out), set.empty() ? "" : "--set " + shell_quoted(set), duration_s, threads);
    if (std::system(line.c_str()) != 0) throw std::runtime_error("the run on ranks failed: " + line);
    return read_summary(out);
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
    return read_summary(o.out_dir);
}

}  // namespace

json run_entry(const json& b, const fs::path& base_dir, std::size_t repeats, const std::atomic<bool>& interrupt) {
    const std::string scene = (base_dir / b.at("scene").get<std::string>()).lexically_normal().string();
    // "set": scene keys overridden, as `run --set` does (the full-scale microcircuit: {brain_scale: 1})
    const std::string set = b.value("set", std::string());
    auto spec = set.empty() ? scenario::read_scenario(scene) : scenario::read_scenario(scene, set);
    const auto scale = b.value("scale", std::size_t{1});
    scale_brain(spec.brain, scale, scene);
    const double duration_s = b.value("duration_s", 1.0);
    const auto threads = b.value("threads", std::size_t{1}), ranks = b.value("ranks", std::size_t{1});
    if (ranks > 1 && scale > 1)
        throw core::input_error({b.at("name").get<std::string>()}, "an entry on ranks runs its scene as it is", "scale 1 with ranks (a scene with a smaller brain instead)");

    std::vector<double> steps, ns_update, ns_event, rtf, wall, ratio, ref_ns_event, build;
    double events = 0, ref_events = 0, bytes_per_synapse = 0;
    std::string reference = "none";
    std::unique_ptr<brain_reference> bare;  // built after the first run shows the scene has no physics
    // an entry may run fewer times than asked: a full-scale brain's build takes a minute
    repeats = std::min(repeats, b.value("repeats", repeats));
    for (std::size_t k = 0; k < repeats && !interrupt.load(); ++k) {
        const json s = ranks > 1 ? run_on_ranks(scene, set, ranks, duration_s, threads) : run_once(spec, duration_s, threads, interrupt);
        const double w = s.at("run_wall_s").get<double>();
        build.push_back(s.at("brain").at("build_s").get<double>());
        bytes_per_synapse = s.at("brain").at("bytes_per_synapse").get<double>();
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
        if (!b.value("bare_reference", true)) continue;  // a brain too large to build twice
        if (!bare) {
            bare = std::make_unique<brain_reference>(spec.brain, brain::build_brain(spec.brain, spec.seed));
            if (bare->unsupported().empty()) reference = "bare brain loop";
        }
        if (!bare->unsupported().empty()) continue;
        // timed right after the entry's run, so both see the machine in the same state
        // on ranks: against the bare loop on as many threads as the ranks have in all
        const reference_run r = bare->run(duration_s, threads * ranks);
        ref_events = static_cast<double>(r.synaptic_events);
        ratio.push_back(w / r.wall_s);
        ref_ns_event.push_back(r.synaptic_events > 0 ? 1e9 * r.wall_s / ref_events : 0);
    }
    const measured sps = measure(steps), cost = measure(ratio);
    json out = {{"name", b.at("name")}, {"scene", b.at("scene")}, {"threads", threads}, {"ranks", ranks}, {"scale", scale},
                {"duration_s", duration_s}, {"repeats", steps.size()},
                {"steps_per_s", sps.median}, {"steps_per_s_spread", sps.spread},
                {"ns_per_neuron_update", median(ns_update)}, {"ns_per_synaptic_event", median(ns_event)},
                {"synaptic_events", events}, {"synaptic_events_per_s", median(wall) > 0 ? events / median(wall) : 0.0},
                {"real_time_factor", median(rtf)}, {"run_wall_s", median(wall)}, {"build_s", median(build)}, {"bytes_per_synapse", bytes_per_synapse},
                {"reference", reference}, {"cost_ratio", cost.median}, {"cost_ratio_spread", cost.spread}};
    if (reference == "bare brain loop") {
        out["reference_ns_per_synaptic_event"] = median(ref_ns_event);
        out["reference_synaptic_events"] = ref_events;
    }
    if (bare && !bare->unsupported().empty()) out["reference_missing"] = bare->unsupported();
    return out;
}

}  // namespace neuroloop::app
