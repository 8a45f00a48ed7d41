#pragma once
// What a run records, kept in memory as well as written to the run directory, for those who
// read it without files (the Python module): the same rows as spikes.csv, events.csv and
// traces.csv, in columns.
#include <cstdint>
#include <string>
#include <vector>

namespace neuroloop::loop {

struct run_log {
    // spikes.csv: recorded populations only
    std::vector<std::uint64_t> spike_step;      ///< brain step of each spike (t = step · dt)
    std::vector<std::uint32_t> spike_neuron;    ///< global neuron index
    // events.csv
    std::vector<double> event_t_ms;
    std::vector<std::string> event_source, event_what, event_detail;
    // traces.csv: trace_names[trace_column[i]] had trace_value[i] at trace_t_ms[i]
    std::vector<std::string> trace_names;
    std::vector<double> trace_t_ms, trace_value;
    std::vector<std::uint32_t> trace_column;
};

}  // namespace neuroloop::loop
