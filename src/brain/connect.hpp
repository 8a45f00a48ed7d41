#pragma once
// Draws the synapses of the projections into one CSR table.
#include "neuroloop/brain/brain_model.hpp"

namespace neuroloop::brain {

/// Where each synapse came from, for probes of projections.
struct synapse_origin {
    std::vector<std::uint32_t> projection;  ///< per synapse, the index of its projection in the spec
    std::vector<std::int64_t> stp_base;     ///< per projection, its first short-term slot, or −1
    std::vector<std::int32_t> stdp_rule;    ///< per projection, its STDP rule, or −1
};

/// Peak bytes per synapse while connect() builds the table, for refusing what cannot be built: the
/// 32-byte draft (in a vector that grows), the stable sort's buffer of half of them, then the
/// table's target, weight and origin. Measured: 54 B (4.3 GB peak for 8·10^7 synapses); a third
/// more for the vector's spare capacity at other sizes.
inline constexpr double bytes_per_synapse = 72;

/// Fills m.synapses and m.max_delay_steps from the projections; m.populations must be built.
synapse_origin connect(const brain_spec& spec, brain_model& m);

/// Compiles the spec's projection traces into m.synapse_probes.
void build_synapse_probes(const brain_spec& spec, brain_model& m, const synapse_origin& origin);

}  // namespace neuroloop::brain
