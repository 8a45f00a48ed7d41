#pragma once
// Neuron positions from a population's placement.
#include <array>
#include <cstdint>
#include <vector>

#include "neuroloop/brain/brain_spec.hpp"

namespace neuroloop::brain {

/// Positions [µm] of the population's neurons; throws input_error if a grid does not hold exactly
/// `size` neurons.
std::vector<std::array<double, 3>> place(const population_spec& p, std::uint64_t seed);

}  // namespace neuroloop::brain
