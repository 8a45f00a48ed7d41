#include "brain_ranks.hpp"

#include <fmt/format.h>

namespace neuroloop::brain {

void check_ranks(const brain_spec& spec) {
    const char* expected = "a run on one rank (without mpirun) for a brain with plasticity";
    for (const auto& p : spec.projections) {
        if (p.short_term)
            throw core::input_error(p.loc, fmt::format("projection '{}': short-term plasticity does not run on several ranks yet", p.name), expected);
        if (p.stdp) throw core::input_error(p.loc, fmt::format("projection '{}': STDP does not run on several ranks yet", p.name), expected);
    }
    for (const auto& t : spec.record.traces)
        if (!t.projection.empty())
            throw core::input_error(t.loc, fmt::format("a probe of projection '{}' does not run on several ranks yet", t.projection), "a run on one rank");
}

void cut_ranks(brain_model& m, const rank_layout& ranks) {
    m.rank = ranks.rank;
    const auto n = static_cast<std::size_t>(ranks.size);
    m.rank_first.resize(n + 1);
    for (std::size_t k = 0; k <= n; ++k) m.rank_first[k] = m.n_neurons * k / n;
}

double synapse_bytes(const brain_model& m) {
    const auto& s = m.synapses;
    if (s.size() == 0) return 0;
    const auto n_segments = static_cast<double>(s.segment_delay.size());
    // per segment: its start, delay, short-term slot and STDP rule in the model, and a split
    // point between two workers' shares in the state (none for one worker)
    const double segments = n_segments * (8 + 2 + 8 + 4 + 4) + 8.0 * static_cast<double>(s.row.size());
    const double weights_in_state = m.stdp.empty() ? 0 : 4;
    return segments / static_cast<double>(s.size()) + sizeof(std::uint32_t) + sizeof(float) + weights_in_state;
}

}  // namespace neuroloop::brain
