#pragma once
// NEF ensembles and decoded connections, compiled into what the spiking brain already runs:
// an ensemble becomes a population of nef_lif neurons with one current receptor per incoming
// connection, and a connection becomes an all-to-all projection whose weights are
// w_ij = α_j e_j · (M d_i) — the pre decoders d, mapped into the post dimensions by M, encoded
// by the post neuron — so delivery, delays and threading are the ones every projection uses.
#include <map>
#include <memory>
#include <string>

#include "neuroloop/brain/brain_model.hpp"
#include "neuroloop/brain/brain_state.hpp"

namespace neuroloop::brain {

struct expanded_spec {
    brain_spec spec;  ///< the brain file's spec plus the ensembles' populations and projections
    std::map<std::string, std::shared_ptr<const nef::ensemble>> ensembles;
};

/// Draws every ensemble and solves every connection's decoders; throws input_error pointing
/// into the brain file, also before an ensemble or connection would take more memory than a brain
/// may (`memory`: the running estimate, in bytes, which the kept weight matrices add to).
expanded_spec expand_ensembles(const brain_spec& spec, std::uint64_t seed, double& memory);

/// m.decoded from the record section's decoded readouts; m.populations must be built.
void build_decoded(const brain_spec& spec, brain_model& m);

/// Advances the decoded readouts over the steps of the last advance from the partitions' logs.
void update_decoded(const brain_model& m, brain_state& s, std::uint64_t first_step, std::uint64_t n_steps);

}  // namespace neuroloop::brain
