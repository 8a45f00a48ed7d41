#pragma once
// The extended gait equation of the NeuroSnake (seed 001, eq. 7 with Table II), the CPG targets
// that reproduce it, and the head-scanning gait.
//
// Module n = 1..N (n = 1 next to the head). Odd modules bend in the lateral plane, even ones in
// the dorsal plane, each with its own parameter set:
//   α(n, t) = C + P·A·sin(Ω·n + ω·t [+ δ for odd n])
//   Ω = (w + x·2/N)·π,     P = clamp(n/N·z + y, 0, 1)
// δ sits on the odd (lateral) wave as in eq. 7 (eq. 6 prints it on the even one; only the
// relative shift between the planes matters).
#include <numbers>
#include <span>
#include <vector>

#include "neuroloop/motor/chain_cpg.hpp"

namespace neuroloop::motor {

/// The parameters of eq. 7; "odd" is the lateral plane, "even" the dorsal one.
struct gait_params {
    double amplitude_odd_rad = 0;   ///< A_odd
    double amplitude_even_rad = 0;  ///< A_even
    double offset_odd_rad = 0;      ///< C_odd; a lateral offset steers the snake
    double offset_even_rad = 0;     ///< C_even
    double cycles_odd = 0;          ///< x_odd: waves along the body
    double cycles_even = 0;         ///< x_even
    double w = 0;                   ///< w, added to x·2/N in Ω (0 in Table II)
    double omega_odd_rad_s = 0;     ///< ω_odd, temporal frequency
    double omega_even_rad_s = 0;    ///< ω_even
    double y = 1;                   ///< y: amplitude scale P at the head end
    double z = 0;                   ///< z: growth of P along the body
    double delta_rad = 0;           ///< δ: phase of the lateral wave relative to the dorsal one
    int modules = 16;               ///< N
};

/// Table II, slithering: A 60°/40°, C 0°/0°, x 1.75/3.5, ω 1/2 rad/s, y 0.3, z 0.7 — and δ = π/2,
/// which the table does not give (see gait.cpp).
gait_params slithering(int modules);

/// Table II, rolling: A 40°/40°, C 0°/0°, Ω 0, ω π/π rad/s, y 1, z 0 — and δ = π/2, which the
/// table does not give: with the two planes a quarter period apart the body's bend rotates
/// about its own axis, which is what makes it roll (in phase it would only rock in one plane).
gait_params rolling(int modules);

/// Ω of module n's plane, (w + x·2/N)·π.
double spatial_frequency(const gait_params& g, int n);
/// P for module n, clamp(n/N·z + y, 0, 1).
double amplitude_scale(const gait_params& g, int n);
/// The unwrapped phase Ω·n + ω·t (+ δ for odd n) of module n.
double gait_phase(const gait_params& g, int n, double t_s);
/// α(n, t) of eq. 7 for module n = 1..N (std::invalid_argument outside).
double gait_angle(const gait_params& g, int n, double t_s);

/// Targets that make a chain_cpg of N units (unit i = module i+1) converge to eq. 7:
/// R_i = P·A, C_i = C, ω_i = ω of the module's plane, and θ_i the gait's phase difference
/// between modules i+1 and i+2 at time t_s, wrapped to (−π, π] so the chain never winds up
/// whole turns. Consecutive modules alternate planes, so θ_i also carries Ω_even·(n+1) − Ω_odd·n
/// and ∓δ, and when ω_odd ≠ ω_even the difference drifts: θ̇_i = ω_{i+1} − ω_i.
cpg_targets gait_cpg_targets(const gait_params& g, double t_s = 0);

/// Unit phases, consistent with the θ of gait_cpg_targets at t_s, at which the CPG's outputs
/// equal gait_angle(n, t_s) once amplitudes have settled. The chain keeps its mean phase, so a
/// CPG started elsewhere converges to the gait's shape shifted by a common phase; pass these to
/// chain_cpg::set_phases to be in step with gait_angle itself.
std::vector<double> gait_phases(const gait_params& g, double t_s = 0);

/// The head-scanning gait: the head sweeps left and right while the body slithers.
struct head_scan_params {
    double amplitude_rad = std::numbers::pi / 2;  ///< ±90°: a 180° scan
    double frequency_hz = 0.1;
    double phase_rad = 0;
};

/// The angle for the first lateral joint (module 1, behind the head) that turns the head to
/// s(t) = A·sin(2π f t + phase) relative to the mean heading of the body, however the body wave
/// bends it. `module_angles` are the angles of modules 1..N (index 0 = module 1, its own value is
/// ignored); only the odd, lateral ones matter.
///
/// Convention: a joint turns the link behind it (tail side) by +angle about the up axis relative
/// to the link in front. With lateral joints l = 1..M and body links S_1..S_M behind them,
/// heading(S_j) = heading(head) + Σ_{l≤j} q_l, so the head's heading relative to the mean body
/// heading is −Σ_l q_l (M − l + 1)/M. Solving for q_1:
///   q_1 = −s(t) − Σ_{l≥2} q_l (M − l + 1)/M.
/// The mean body heading stands in for the direction of travel, which a slithering body keeps
/// while its links swing; links are taken as equally long.
double head_scan_angle(const head_scan_params& s, double t_s, std::span<const double> module_angles);

}  // namespace neuroloop::motor
