#pragma once
// The points and target values an NEF readout's decoders are fitted to.
#include <cstdint>

#include <Eigen/Dense>

#include "neuroloop/brain/brain_spec.hpp"
#include "neuroloop/brain/nef.hpp"

namespace neuroloop::brain {

struct fit_set {
    Eigen::MatrixXd points, targets;  ///< one row per point
};

/// Identity and expressions: the function at the ensemble's evaluation points (Nengo's number of
/// them, uniform in its ball). Samples: the given pairs. Throws input_error at the function for
/// an expression that does not parse or samples of the wrong width.
fit_set function_targets(const nef_function_spec& f, const nef::ensemble& e, std::uint64_t rng_key);

/// Decoders of `f` for the ensemble: neurons × outputs.
Eigen::MatrixXd function_decoders(const nef_function_spec& f, const nef::ensemble& e, std::uint64_t rng_key);

}  // namespace neuroloop::brain
