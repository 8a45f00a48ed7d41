// spikes.h5 in SONATA's spike format: /spikes/<population>/timestamps [ms] and node_ids, each
// population sorted by time (spikes.csv already is: rows are written step by step).
#include "neuroloop/io/nwb_file.hpp"
#include "nwb_h5.hpp"
#include "nwb_run_files.hpp"

namespace neuroloop::io {

void write_sonata_spikes(const export_inputs& in) {
    const auto pops = read_spikes(in.run_dir, in.populations);
    h5::file f(in.run_dir + "/spikes.h5");
    // SONATA's file signature and version
    h5::attr_u32(f.root(), "magic", {0x0A7A});
    h5::attr_u32(f.root(), "version", {0, 1});
    const auto spikes = h5::group(f.root(), "spikes");
    for (const auto& p : pops) {
        const auto g = h5::group(spikes.get(), p.name);
        h5::attr(g.get(), "sorting", "by_time");
        h5::write(g.get(), "timestamps", p.t_ms);
        h5::attr(h5::dataset(g.get(), "timestamps").get(), "units", "ms");
        h5::write(g.get(), "node_ids", p.neuron);
    }
    f.publish();
}

}  // namespace neuroloop::io
