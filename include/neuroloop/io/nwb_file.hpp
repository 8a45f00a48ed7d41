#pragma once
// The run directory in the field's formats, made from its own files (spikes.csv, traces.csv,
// events.csv, summary.json, inputs/) after the run, so exporting adds nothing to the loop:
// - run.nwb, an NWB 2.7 file (HDF5): spikes as the Units table, each traces.csv probe as a
//   TimeSeries in acquisition/ with its unit, events.csv as the TimeIntervals table
//   intervals/events, and the scene's text, command line, revision and input hashes in general/;
// - spikes.h5, a SONATA spike file: /spikes/<population>/{timestamps [ms], node_ids}, by time.
// README.md's "NWB and SONATA files" gives the layout. Both are published by rename, complete or not at all.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace neuroloop::io {

/// A population of the brain, in the brain's order: the Units table has a row for every neuron,
/// spiking or not, and SONATA a population for each.
struct population_size {
    std::string name;
    std::size_t size = 0;
};

/// What an export is made from.
struct export_inputs {
    std::string run_dir;
    std::vector<population_size> populations;
};

/// Writes run_dir/run.nwb; throws write_error (a missing or unreadable file of the run).
void write_nwb(const export_inputs& in);

/// Writes run_dir/spikes.h5; throws write_error.
void write_sonata_spikes(const export_inputs& in);

/// The unit NWB gives a probe of traces.csv, named as the recorders name it, and the factor
/// that takes the stored values to it (brain.<population>[i].v is in mV: "volts", 0.001);
/// "n/a" for a signal whose name does not say its unit.
struct probe_unit {
    std::string unit;
    double conversion = 1;
};
probe_unit unit_of_probe(std::string_view probe);

}  // namespace neuroloop::io
