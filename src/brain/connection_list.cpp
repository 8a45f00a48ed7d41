// A projection's synapses read back from the compiled table: what the PyNN backend's
// Projection.get returns, for connections that the engine drew.
#include <algorithm>
#include <stdexcept>

#include "neuroloop/brain/brain.hpp"

namespace neuroloop::brain {

connection_list connections_of(const brain_model& m, const brain_state& s, std::uint32_t projection) {
    if (m.synapse_projection.size() != m.synapses.size())
        throw std::logic_error("the brain keeps no connections (its record: {connections: true} asks for them)");
    const auto& t = m.synapses;
    const auto& w = s.weights.empty() ? t.weight : s.weights;
    connection_list out;
    std::size_t post_pop = 0;
    for (std::size_t g = 0; g < m.n_neurons; ++g) {
        const auto& pre = m.populations[m.population_of(g)];
        for (std::uint64_t seg = t.row[g]; seg < t.row[g + 1]; ++seg)
            for (std::uint64_t k = t.segment[seg]; k < t.segment[seg + 1]; ++k) {
                if (m.synapse_projection[k] != projection) continue;
                // the population whose inputs hold the target: one projection has one, found once
                while (!(t.target[k] >= m.populations[post_pop].input_base &&
                         t.target[k] < m.populations[post_pop].input_base + m.populations[post_pop].size * m.populations[post_pop].receptors.size()))
                    post_pop = (post_pop + 1) % m.populations.size();
                const auto& post = m.populations[post_pop];
                out.pre.push_back(static_cast<std::uint32_t>(g - pre.first));
                out.post.push_back(static_cast<std::uint32_t>((t.target[k] - post.input_base) / post.receptors.size()));
                out.weight.push_back(w[k]);
                out.delay_steps.push_back(t.segment_delay[seg]);
            }
    }
    return out;
}

}  // namespace neuroloop::brain
