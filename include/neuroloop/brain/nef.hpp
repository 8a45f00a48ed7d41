#pragma once
// The Neural Engineering Framework (Eliasmith & Anderson 2003) as Nengo builds it: an ensemble
// of LIF neurons represents a vector x through encoders, gains and biases; a function of x is
// read out of the neurons' rates by linear decoders solved by L2-regularised least squares.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "neuroloop/brain/brain_spec.hpp"

namespace neuroloop::brain::nef {

/// A drawn ensemble. Neuron i receives J = bias_i + gain_i · (e_i · x) / radius.
struct ensemble {
    std::size_t dimensions = 1;
    double radius = 1, tau_rc_ms = 20, tau_ref_ms = 2;
    Eigen::MatrixXd encoders;  ///< neurons × dimensions, unit rows
    Eigen::VectorXd gain, bias;
    /// gain_i e_i / radius: x ↦ input current is one matrix–vector product
    Eigen::MatrixXd scaled_encoders;
    std::size_t size() const { return static_cast<std::size_t>(gain.size()); }
};

/// Steady LIF rate [Hz] for a normalised input current (threshold 1): 0 at or below it.
double lif_rate(double j, double tau_rc_ms, double tau_ref_ms);

/// Draws an ensemble: max rates and intercepts uniform in their ranges, encoders uniform on the
/// unit sphere. Throws std::invalid_argument for a max rate above 1/τ_ref.
ensemble make_ensemble(const ensemble_spec& p, std::uint64_t rng_key);

/// Points uniform in the ball of the ensemble's radius, one per row: where decoders are fitted.
Eigen::MatrixXd eval_points(const ensemble& e, std::size_t n, std::uint64_t rng_key);
/// Nengo's default number of evaluation points.
std::size_t default_eval_points(const ensemble& e);

/// Steady rates [Hz] at each point (row): points × neurons.
Eigen::MatrixXd activities(const ensemble& e, const Eigen::MatrixXd& points);

/// Decoders D (neurons × outputs) minimising |A D − Y|² + m σ² |D|², σ = reg · max(A), m the
/// number of points: Nengo's LstsqL2 with its default reg = 0.1.
Eigen::MatrixXd solve_decoders(const Eigen::MatrixXd& activities, const Eigen::MatrixXd& targets, double reg = 0.1);

}  // namespace neuroloop::brain::nef
