#include <filesystem>
#include "summary.hpp"

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "neuroloop/brain/rank_exchange.hpp"
#include "neuroloop/io/output_file.hpp"

namespace neuroloop::loop {

namespace {
// the process's peak resident memory so far, from the kernel (ru_maxrss is in KiB on Linux)
double peak_resident_bytes() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return 1024.0 * static_cast<double>(u.ru_maxrss);
}

// what the live page cost (snapshots published, those a client polled too slowly for), what its
// server refused, and what became of the frames browsers sent
nlohmann::json live_json(const live_stats& l) {
    auto cameras = nlohmann::json::object();
    for (const auto& c : l.cameras) {
        const auto& f = c.frames;
        cameras[c.name] = {{"accepted", f.accepted}, {"read", f.read}, {"replaced_unread", f.replaced}, {"refused_busy", c.refused_busy},
                           {"dropped", {{"too_large", f.too_large}, {"not_jpeg", f.not_jpeg}, {"wrong_size", f.wrong_size}, {"undecodable", f.undecodable}}}};
    }
    return {{"published", l.published}, {"dropped_snapshots", l.dropped}, {"max_clients", l.max_clients}, {"paused_s", l.paused_s},
            {"forbidden_requests", l.forbidden}, {"connections_evicted", l.connections_evicted}, {"connections_refused", l.connections_refused},
            {"browser_cameras", cameras}};
}
}  // namespace

std::string run_status(const run_profile& p) {
    if (!p.error.empty()) return "failed";
    if (!p.failure.empty()) return "numerical_failure";
    if (p.stopped) return "stopped";
    return p.interrupted ? "interrupted" : "completed";
}

void write_summary(const std::string& path, const trial_state& state, const recorder& rec, const run_profile& p) {
    const auto& spec = state.model().spec;
    const auto& brain = state.model().brain;
    const stage_times& t = p.stages;
    const brain::rank_exchange* ranks = state.brain().exchange.get();
    const double sim_s = static_cast<double>(p.steps) * core::to_s(spec.step);
    const auto per_s = [&](double x) { return p.run_s > 0 ? x / p.run_s : 0.0; };
    std::uint64_t events = 0, spikes_all = 0, membrane_neurons = 0, membrane_spikes = 0;
    for (const auto& part : state.brain().partitions) events += part.events;
    nlohmann::json spikes = nlohmann::json::object(), rates = nlohmann::json::object();
    for (std::size_t i = 0; i < brain.populations.size(); ++i) {
        const auto& pop = brain.populations[i];
        const std::uint64_t n = state.spike_counts()[i];
        spikes[pop.name] = n;
        rates[pop.name] = sim_s > 0 ? static_cast<double>(n) / static_cast<double>(pop.size) / sim_s : 0.0;
        spikes_all += n;
        if (!pop.model->is_source()) membrane_neurons += pop.size, membrane_spikes += n;
    }
    const double mean_rate = membrane_neurons && sim_s > 0
                                 ? static_cast<double>(membrane_spikes) / static_cast<double>(membrane_neurons) / sim_s
                                 : 0.0;
    nlohmann::json metrics = {{"mean_rate_hz", mean_rate}, {"isi_cv", rec.isi_cv()}, {"total_spikes", spikes_all}};
    for (const auto& [name, value] : p.metrics) metrics[name] = value;
    nlohmann::json inputs = nlohmann::json::array();
    for (const auto& i : p.provenance.inputs) {
        inputs.push_back({{"role", i.role}, {"path", i.path}, {"sha256", i.sha256}});
        if (!i.copy.empty()) inputs.back()["copy"] = i.copy;
    }
    const nlohmann::json j = {
        {"status", run_status(p)},
        {"scenario", spec.file},
        {"name", spec.name},
        {"seed", p.seed},
        {"threads", p.threads},
        {"version", NEUROLOOP_VERSION},
        {"revision", git_revision},
        {"command_line", p.provenance.command_line},
        {"inputs", inputs},
        {"simulated_s", sim_s},
        {"setup_wall_s", p.setup_s},
        {"run_wall_s", p.run_s},
        {"run_cpu_s", p.run_cpu_s},
        {"wall_s", p.setup_s + p.run_s},
        {"real_time_factor", per_s(sim_s)},
        {"steps", p.steps},
        {"step_ms", core::to_ms(spec.step)},
        {"steps_per_s", per_s(static_cast<double>(p.steps))},
        {"brain_dt_ms", brain.dt_ms},
        {"neuron_updates", static_cast<std::uint64_t>(brain.n_neurons) * p.steps * p.brain_steps_per_step},
        {"synapses", ranks ? ranks->synapses_all : brain.synapses.size()},
        // what the brain's build and its synapses took (on several ranks: the longest build, rank 0's bytes)
        {"brain", {{"ranks", brain.n_ranks()}, {"build_s", ranks ? ranks->build_s_max : brain.build_s},
                   {"bytes_per_synapse", brain.resident_bytes_per_synapse}, {"peak_resident_bytes", peak_resident_bytes()}}},
        {"synaptic_events", events},
        // wall seconds per stage; advance is brain ‖ world ‖ render together (see step.cpp)
        {"component_s", {{"advance", t.advance}, {"brain", t.brain}, {"world", t.world}, {"world_ode", p.world_ode_s}, {"render", t.render},
                         {"render_sensors", t.render_sensors}, {"render_filmed", t.render_filmed},
                         {"take", t.take}, {"sense_read", t.sense_read}, {"sense", t.sense}, {"record", t.record}, {"transfer", t.transfer}, {"motor", t.motor},
                         {"video", t.video}, {"encode", p.encode_s}}},
        {"frames_rendered", p.render_frames},
        {"video", p.video.path.empty() ? nlohmann::json(nullptr)
                                       : nlohmann::json{{"file", std::filesystem::path(p.video.path).filename().string()}, {"codec", p.video.codec},
                                                        {"frames", p.video.frames}, {"dropped_frames", p.video.dropped},
                                                        {"lost_frames", p.video.lost}, {"error", p.video.error},
                                                        {"start_s", p.video.start_s}, {"sound", p.video.sound}, {"sound_s", p.video.sound_s}}},
        {"deadline_misses", p.deadline_misses},
        {"max_lag_ms", p.max_lag_ms},
        {"realtime", p.realtime},
        // how far each paced step ended behind the wall clock, and what was dropped for it
        {"realtime_lag_ms", p.lag.steps() == 0 ? nlohmann::json(nullptr)
                                               : nlohmann::json{{"median", p.lag.quantile_ms(0.5)}, {"p99", p.lag.quantile_ms(0.99)},
                                                                {"p99_9", p.lag.quantile_ms(0.999)}, {"max", p.lag.max_ms()},
                                                                {"steps", p.lag.steps()}, {"over_5ms", p.lag.over(5)}, {"over_20ms", p.lag.over(20)},
                                                                {"fell_behind", p.fell_behind}, {"filmed_frames_skipped", p.filmed_skipped}}},
        {"spikes", spikes},
        {"rates_hz", rates},
        {"interrupted", p.interrupted},
        {"stopped", p.stopped},
        {"live", p.live ? live_json(*p.live) : nlohmann::json(nullptr)},
        {"ros2", p.ros2 ? nlohmann::json{{"published", p.ros2->published}, {"commands_taken", p.ros2->commands_taken},
                                         {"commands_dropped", p.ros2->commands_dropped}, {"commands_replaced", p.ros2->commands_replaced},
                                         {"images_taken", p.ros2->images_taken}, {"images_dropped", p.ros2->images_dropped},
                                         {"states_taken", p.ros2->states_taken}, {"states_dropped", p.ros2->states_dropped}}
                        : nlohmann::json(nullptr)},
        {"failure", p.failure},
        {"metrics", metrics},
        {"error", p.error},
    };
    // a byte that is not UTF-8 (in a path, or a URDF's robot name) must not cost the whole summary
    io::write_file(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace neuroloop::loop
