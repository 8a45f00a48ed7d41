#pragma once
// Appends the trial's outputs as it runs: spikes.csv, traces.csv, events.csv and the raster,
// plus the per-population counts and ISI statistics that summary.json reports.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/io/output_file.hpp"
#include "neuroloop/io/raster.hpp"
#include "neuroloop/io/video_frame.hpp"
#include "neuroloop/loop/run_log.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::loop {

class live_view;

class recorder {
public:
    /// Records the brain's probes and the signals `traced` (indexes into bus, in that order).
    recorder(const std::string& dir, const brain::brain_model& m, const core::signal_bus& bus, std::vector<std::size_t> traced, double duration_ms);
    /// The signals a scene's trace_signals patterns name, in the bus's order (every one without
    /// patterns); throws input_error at a pattern that matches no signal.
    static std::vector<std::size_t> traced_signals(const scenario::scenario_spec& spec, const core::signal_bus& bus);

    /// One spike of the last brain advance, in the order brain::for_each_spike gives them.
    void spike(const brain::spike& sp);
    /// One row per probe and signal at time t.
    void traces(double t_ms, const brain::brain_state& s, const core::signal_bus& bus);
    /// One row of events.csv; each field is quoted if it holds a comma, quote or line break.
    void event(double t_ms, std::string_view source, std::string_view what, std::string_view detail = {});
    /// Also feeds every spike to the video's raster strip.
    void feed(io::raster_strip* strip) { strip_ = strip; }
    /// Also keeps every row in `log`, in columns (from now on).
    void keep(run_log* log);
    /// Also hands every events.csv row to `view` as it is written (from now on).
    void tell(live_view* view) { live_ = view; }

    /// Mean over neurons with at least two intervals of CV = sd(ISI)/mean(ISI), for populations
    /// that are not spike sources; 0 when no neuron qualifies.
    double isi_cv() const;
    /// Writes out the whole rows recorded so far, so a killed run keeps them; throws io::write_error.
    void flush();
    /// Flushes and closes every file and writes raster.png up to end_ms.
    void finish(double end_ms);

private:
    const brain::brain_model& m_;
    io::output_file spikes_, traces_, events_;
    io::raster raster_;
    std::string dir_;
    std::vector<double> last_spike_ms_, isi_sum_, isi_sq_;
    std::vector<std::uint32_t> isi_n_;
    // CSV fields quoted once here, not per row
    std::vector<std::string> population_fields_, probe_fields_, synapse_probe_fields_, signal_fields_;
    std::vector<std::vector<std::string>> decoded_fields_;  ///< per readout, per dimension
    std::vector<std::string> trace_names_;  ///< traces.csv's probe column, unquoted, in row order
    std::vector<std::size_t> traced_;       ///< the signals recorded, as bus indexes
    io::raster_strip* strip_ = nullptr;
    run_log* log_ = nullptr;
    live_view* live_ = nullptr;
};

}  // namespace neuroloop::loop
