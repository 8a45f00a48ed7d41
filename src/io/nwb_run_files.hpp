#pragma once
// The run directory's recordings as the exports read them: spikes.csv and traces.csv parsed
// into columns, with each bad row named as file:line.
#include <cstdint>
#include <string>
#include <vector>

#include "neuroloop/io/nwb_file.hpp"

namespace neuroloop::io {

/// One population's spikes in the order of spikes.csv (time order).
struct population_spikes {
    std::string name;
    std::size_t size = 0;
    std::vector<double> t_ms;
    std::vector<std::uint64_t> neuron;
};

/// spikes.csv split by population, one entry per population of `populations` in its order;
/// throws write_error for a row of a population not listed or a neuron past its size.
std::vector<population_spikes> read_spikes(const std::string& run_dir, const std::vector<population_size>& populations);

/// One probe of traces.csv: its samples in time order.
struct probe_trace {
    std::string probe;
    std::vector<double> t_ms, value;
};

/// traces.csv split by probe, in the order the probes first appear; none without traces.csv.
std::vector<probe_trace> read_traces(const std::string& run_dir);

}  // namespace neuroloop::io
