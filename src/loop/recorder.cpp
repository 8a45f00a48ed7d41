#include "recorder.hpp"

#include <fnmatch.h>

#include <cmath>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"
#include "neuroloop/io/csv.hpp"
#include "neuroloop/loop/live_view.hpp"

namespace neuroloop::loop {

namespace {
std::vector<io::raster_group> groups_of(const brain::brain_model& m) {
    std::vector<io::raster_group> g;
    for (const auto& p : m.populations)
        if (p.recorded) g.push_back({p.name, p.first, p.size});
    return g;
}
}  // namespace

recorder::recorder(const std::string& dir, const brain::brain_model& m, const core::signal_bus& bus, std::vector<std::size_t> traced,
                   double duration_ms)
    : m_(m),
      spikes_(dir + "/spikes.csv"),
      traces_(dir + "/traces.csv"),
      events_(dir + "/events.csv"),
      raster_(groups_of(m), duration_ms),
      dir_(dir),
      last_spike_ms_(m.n_neurons, -1),
      isi_sum_(m.n_neurons, 0),
      isi_sq_(m.n_neurons, 0),
      isi_n_(m.n_neurons, 0),
      traced_(std::move(traced)) {
    for (const auto& p : m.populations) population_fields_.push_back(io::csv_field(p.name));
    for (const auto& p : m.probes) probe_fields_.push_back(io::csv_field(p.name)), trace_names_.push_back(p.name);
    for (const auto& p : m.synapse_probes) synapse_probe_fields_.push_back(io::csv_field(p.name)), trace_names_.push_back(p.name);
    for (const auto& r : m.decoded) {
        decoded_fields_.emplace_back();
        for (std::size_t k = 0; k < r.dimensions; ++k) {
            trace_names_.push_back(fmt::format("brain.{}.decoded[{}]", r.name, k));
            decoded_fields_.back().push_back(io::csv_field(trace_names_.back()));
        }
    }
    for (const std::size_t i : traced_) signal_fields_.push_back(io::csv_field(bus.names()[i])), trace_names_.push_back(bus.names()[i]);
    spikes_.write("t_ms,population,neuron\n");
    traces_.write("t_ms,probe,value\n");
    events_.write("t_ms,source,event,detail\n");
}

std::vector<std::size_t> recorder::traced_signals(const scenario::scenario_spec& spec, const core::signal_bus& bus) {
    const auto& names = bus.names();
    std::vector<std::size_t> all(names.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    if (!spec.trace_signals) return all;
    std::vector<bool> chosen(names.size(), false);
    for (const auto& [pattern, loc] : *spec.trace_signals) {
        bool matched = false;
        for (std::size_t i = 0; i < names.size(); ++i)
            if (fnmatch(pattern.c_str(), names[i].c_str(), 0) == 0) chosen[i] = matched = true;
        if (!matched)
            throw core::input_error(loc, fmt::format("trace_signals: '{}' matches no signal{}", core::echo(pattern), core::did_you_mean(pattern, names)),
                                    "a signal's name or a pattern with * and ? (`neuroloop check --wiring` lists the signals)");
    }
    std::vector<std::size_t> traced;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (chosen[i]) traced.push_back(i);
    return traced;
}

void recorder::spike(const brain::spike& sp) {
    const std::size_t p = m_.population_of(sp.neuron);
    const auto& pop = m_.populations[p];
    const core::tick t_us = static_cast<core::tick>(sp.step) * m_.dt_ticks;
    const double t = core::to_ms(t_us);
    if (last_spike_ms_[sp.neuron] >= 0) {
        const double isi = t - last_spike_ms_[sp.neuron];
        isi_sum_[sp.neuron] += isi;
        isi_sq_[sp.neuron] += isi * isi;
        ++isi_n_[sp.neuron];
    }
    last_spike_ms_[sp.neuron] = t;
    if (strip_) strip_->add(t, sp.neuron);
    if (!pop.recorded) return;
    if (log_) log_->spike_step.push_back(sp.step), log_->spike_neuron.push_back(sp.neuron);
    // t_ms from integer ticks: exact, and no float formatting on the hottest output
    spikes_.put_uint(static_cast<std::uint64_t>(t_us / core::ticks_per_ms));
    spikes_.put('.');
    spikes_.put_uint(static_cast<std::uint64_t>(t_us % core::ticks_per_ms), 3);
    spikes_.put(',');
    spikes_.put(population_fields_[p]);
    spikes_.put(',');
    spikes_.put_uint(sp.neuron - pop.first);
    spikes_.end_row();
    raster_.add(t, sp.neuron);
}

void recorder::traces(double t_ms, const brain::brain_state& s, const core::signal_bus& bus) {
    std::uint32_t column = 0;
    const auto row = [&](const std::string& field, double value) {
        traces_.print("{:.3f},{},{:.9g}", t_ms, field, value);
        traces_.end_row();
        if (log_) log_->trace_t_ms.push_back(t_ms), log_->trace_value.push_back(value), log_->trace_column.push_back(column);
        ++column;
    };
    for (std::size_t i = 0; i < m_.probes.size(); ++i) row(probe_fields_[i], brain::read_probe(m_, s, m_.probes[i]));
    for (std::size_t i = 0; i < m_.synapse_probes.size(); ++i) row(synapse_probe_fields_[i], brain::read_probe(m_, s, m_.synapse_probes[i]));
    for (std::size_t r = 0; r < m_.decoded.size(); ++r)
        for (std::size_t k = 0; k < s.decoded[r].size(); ++k) row(decoded_fields_[r][k], s.decoded[r][k]);
    for (std::size_t i = 0; i < traced_.size(); ++i) row(signal_fields_[i], bus.read(traced_[i]));
}

void recorder::event(double t_ms, std::string_view source, std::string_view what, std::string_view detail) {
    events_.print("{:.3f},", t_ms);
    events_.put_field(source);
    events_.put(',');
    events_.put_field(what);
    events_.put(',');
    events_.put_field(detail);
    events_.end_row();
    if (live_) live_->event(t_ms, source, what, detail);
    if (log_) {
        log_->event_t_ms.push_back(t_ms);
        log_->event_source.emplace_back(source);
        log_->event_what.emplace_back(what);
        log_->event_detail.emplace_back(detail);
    }
}

void recorder::keep(run_log* log) {
    log_ = log;
    if (log_) log_->trace_names = trace_names_;
}

double recorder::isi_cv() const {
    double sum = 0;
    std::size_t n = 0;
    for (const auto& pop : m_.populations) {
        if (pop.model->is_source()) continue;
        for (std::size_t g = pop.first; g < pop.first + pop.size; ++g) {
            if (isi_n_[g] < 2) continue;
            const double mean = isi_sum_[g] / isi_n_[g];
            const double var = std::max(0.0, isi_sq_[g] / isi_n_[g] - mean * mean);
            sum += std::sqrt(var) / mean;
            ++n;
        }
    }
    return n ? sum / static_cast<double>(n) : 0.0;
}

void recorder::flush() {
    spikes_.flush();
    traces_.flush();
    events_.flush();
}

void recorder::finish(double end_ms) {
    spikes_.close();
    traces_.close();
    events_.close();
    raster_.write_png(dir_ + "/raster.png", end_ms);
}

}  // namespace neuroloop::loop
