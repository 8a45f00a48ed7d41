#pragma once
// Draws the synapses of the projections into one CSR table.
#include "neuroloop/brain/brain_model.hpp"

namespace neuroloop::brain {

/// Fills m.synapses and m.max_delay_steps from the projections; m.populations must be built.
void connect(const brain_spec& spec, brain_model& m);

}  // namespace neuroloop::brain
