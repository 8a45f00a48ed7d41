#pragma once
// The chain-coupled central pattern generator of the NeuroSnake (seed 001, eqs. 2–5): N units,
// each a phase oscillator with a PD-controlled amplitude and bias, coupled to its neighbours.
//
//   r̈_i = a [a/4 (R_i − r_i) − ṙ_i]           amplitude, eq. 2
//   c̈_i = a [a/4 (C_i − c_i) − ċ_i]           bias, eq. 3
//   φ̇_i = ω_i − ∂U/∂φ_i,   U = ½ μ Σ_{i=1}^{N−1} (φ_{i+1} − φ_i − θ_i)²      eq. 4
//   x_i = c_i + r_i sin φ_i                    output, eq. 5
//
// The amplitude and bias equations are critically damped (a double pole at −a/2), so a new
// target is approached without overshoot. The phase equation is the linear gradient system of
// eq. 4, φ̇ = ω + AΦ + BΘ̃: with D the (N−1)×N difference matrix of the chain,
// (DΦ)_i = φ_{i+1} − φ_i, the gradient of U is μ Dᵀ(DΦ − Θ̃), hence
//   A = −μ DᵀD   (−μ times the Laplacian of the chain: −μ on the end diagonals, −2μ inside,
//                 +μ next to the diagonal)
//   B =  μ Dᵀ    (N×(N−1): unit i is pushed by +μ θ_{i−1} and −μ θ_i).
// U vanishes exactly when every phase difference equals its θ_i, so the differences converge to
// θ exponentially, the slowest mode at the smallest nonzero eigenvalue of μ DᵀD,
// μ·2(1 − cos(π/N)). U depends on differences only: the mean phase runs freely at the mean ω.
//
// Extension beyond the paper: a θ_i may drift at a constant rate θ̇_i. When neighbours run at
// different ω (the slithering gait's lateral and dorsal waves, 1 and 2 rad/s), their phase
// difference grows as (ω_{i+1} − ω_i) t; with θ̇_i set to that, the gait is an exact solution
// of the chain instead of being pulled to a compromise frequency. θ̇ = 0 is eq. 4 as printed.
#include <cstddef>
#include <span>
#include <vector>

namespace neuroloop::motor {

/// Targets for every unit of a chain: what the high-level controller sets at run time.
struct cpg_targets {
    std::vector<double> amplitude_rad;         ///< R_i, N values
    std::vector<double> bias_rad;              ///< C_i, N values
    std::vector<double> frequency_rad_s;       ///< ω_i, N values
    std::vector<double> phase_lag_rad;         ///< θ_i = desired φ_{i+1} − φ_i, N−1 values
    std::vector<double> phase_lag_rate_rad_s;  ///< θ̇_i, N−1 values, or empty for all 0
};

/// A chain of N coupled oscillators, integrated with classical RK4. Targets may change at any
/// time; the state (and so the output) stays continuous. Stepping allocates nothing.
class chain_cpg {
public:
    /// `units` ≥ 1, `a_per_s` > 0 (convergence rate of amplitude and bias), `mu_per_s` ≥ 0
    /// (coupling gain); throws std::invalid_argument otherwise. Starts at rest: r = c = φ = 0,
    /// all targets 0.
    explicit chain_cpg(std::size_t units, double a_per_s = 10, double mu_per_s = 5);

    std::size_t units() const { return n_; }
    double a_per_s() const { return a_; }
    double mu_per_s() const { return mu_; }

    /// Target amplitude R_i of unit i.
    void set_amplitude(std::size_t i, double r_rad);
    /// Target bias C_i of unit i.
    void set_bias(std::size_t i, double c_rad);
    /// Intrinsic frequency ω_i of unit i.
    void set_frequency(std::size_t i, double omega_rad_s);
    /// Desired phase difference θ_i = φ_{i+1} − φ_i between units i and i+1 (i < N−1), drifting
    /// at `rate_rad_s` from now on.
    void set_phase_lag(std::size_t i, double theta_rad, double rate_rad_s = 0);
    /// All targets at once; the vectors must have the sizes documented in cpg_targets
    /// (std::invalid_argument otherwise). Does not allocate.
    void set_targets(const cpg_targets& t);

    /// Places the oscillators at the given phases (N values). The output jumps: for
    /// initialisation, e.g. to start in step with a gait equation.
    void set_phases(std::span<const double> phi_rad);

    /// Advances the state by dt seconds.
    void step(double dt_s);

    /// Outputs x_i = c_i + r_i sin φ_i, N values.
    std::span<const double> outputs() const { return x_; }
    double output(std::size_t i) const { return x_[i]; }
    double amplitude(std::size_t i) const { return y_[i]; }
    double bias(std::size_t i) const { return y_[2 * n_ + i]; }
    double phase(std::size_t i) const { return y_[4 * n_ + i]; }
    /// φ̇_i from eq. 4 at the present state.
    double phase_velocity(std::size_t i) const;
    /// The present targets (θ_i as drifted so far).
    const cpg_targets& targets() const { return targets_; }

private:
    // dy/dt at state y, with the phase lags advanced by s seconds into the step
    void derivative(const std::vector<double>& y, double s, std::vector<double>& dy) const;
    void update_outputs();

    std::size_t n_;
    double a_, mu_;
    cpg_targets targets_;
    // state [r | ṙ | c | ċ | φ], N values each
    std::vector<double> y_;
    std::vector<double> x_;
    // RK4 stages and the stage state, allocated once
    std::vector<double> k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace neuroloop::motor
