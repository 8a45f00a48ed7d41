#include "neuroloop/motor/gait.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace neuroloop::motor {

namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;

void check_modules(const gait_params& g) {
    if (g.modules < 1) throw std::invalid_argument("gait: needs at least one module (got " + std::to_string(g.modules) + ")");
}
void check_module(const gait_params& g, int n) {
    check_modules(g);
    if (n < 1 || n > g.modules)
        throw std::invalid_argument("gait: module " + std::to_string(n) + " outside 1.." + std::to_string(g.modules));
}
bool lateral(int n) { return n % 2 == 1; }
// the nearest representative in [−π, π]
double wrap(double a) { return std::remainder(a, 2 * pi); }
}  // namespace

gait_params slithering(int modules) {
    gait_params g;
    g.amplitude_odd_rad = 60 * deg;
    g.amplitude_even_rad = 40 * deg;
    g.cycles_odd = 1.75;
    g.cycles_even = 3.5;
    g.omega_odd_rad_s = 1;
    g.omega_even_rad_s = 2;
    g.y = 0.3;
    g.z = 0.7;
    // Table II gives no δ for slithering; a quarter period lifts the body where it bends most
    // (sinus lifting): measured in the ODE world, 4x the distance that δ = 0 covers
    g.delta_rad = pi / 2;
    g.modules = modules;
    check_modules(g);
    return g;
}

gait_params rolling(int modules) {
    gait_params g;
    g.amplitude_odd_rad = 40 * deg;
    g.amplitude_even_rad = 40 * deg;
    g.omega_odd_rad_s = pi;
    g.omega_even_rad_s = pi;
    g.y = 1;
    g.z = 0;
    g.delta_rad = pi / 2;
    g.modules = modules;
    check_modules(g);
    return g;
}

double spatial_frequency(const gait_params& g, int n) {
    check_module(g, n);
    const double x = lateral(n) ? g.cycles_odd : g.cycles_even;
    return (g.w + x * 2 / g.modules) * pi;
}

double amplitude_scale(const gait_params& g, int n) {
    check_module(g, n);
    return std::clamp(static_cast<double>(n) / g.modules * g.z + g.y, 0.0, 1.0);
}

double gait_phase(const gait_params& g, int n, double t_s) {
    const double omega = lateral(n) ? g.omega_odd_rad_s : g.omega_even_rad_s;
    return spatial_frequency(g, n) * n + omega * t_s + (lateral(n) ? g.delta_rad : 0.0);
}

double gait_angle(const gait_params& g, int n, double t_s) {
    const double c = lateral(n) ? g.offset_odd_rad : g.offset_even_rad;
    const double a = lateral(n) ? g.amplitude_odd_rad : g.amplitude_even_rad;
    return c + amplitude_scale(g, n) * a * std::sin(gait_phase(g, n, t_s));
}

cpg_targets gait_cpg_targets(const gait_params& g, double t_s) {
    check_modules(g);
    const auto n_units = static_cast<std::size_t>(g.modules);
    cpg_targets t;
    t.amplitude_rad.resize(n_units);
    t.bias_rad.resize(n_units);
    t.frequency_rad_s.resize(n_units);
    t.phase_lag_rad.resize(n_units - 1);
    t.phase_lag_rate_rad_s.resize(n_units - 1);
    for (int n = 1; n <= g.modules; ++n) {
        const auto i = static_cast<std::size_t>(n - 1);
        t.amplitude_rad[i] = amplitude_scale(g, n) * (lateral(n) ? g.amplitude_odd_rad : g.amplitude_even_rad);
        t.bias_rad[i] = lateral(n) ? g.offset_odd_rad : g.offset_even_rad;
        t.frequency_rad_s[i] = lateral(n) ? g.omega_odd_rad_s : g.omega_even_rad_s;
    }
    // the difference of the full phases, so each link carries its own planes' Ω, ω and δ
    for (int n = 1; n < g.modules; ++n) {
        const auto i = static_cast<std::size_t>(n - 1);
        t.phase_lag_rad[i] = wrap(gait_phase(g, n + 1, t_s) - gait_phase(g, n, t_s));
        t.phase_lag_rate_rad_s[i] = t.frequency_rad_s[i + 1] - t.frequency_rad_s[i];
    }
    return t;
}

std::vector<double> gait_phases(const gait_params& g, double t_s) {
    const cpg_targets t = gait_cpg_targets(g, t_s);
    std::vector<double> phi(t.amplitude_rad.size());
    // accumulate the wrapped lags so the phases sit exactly at the chain's equilibrium
    phi[0] = wrap(gait_phase(g, 1, t_s));
    for (std::size_t i = 0; i + 1 < phi.size(); ++i) phi[i + 1] = phi[i] + t.phase_lag_rad[i];
    return phi;
}

double head_scan_angle(const head_scan_params& s, double t_s, std::span<const double> module_angles) {
    // lateral joints l = 1..M sit at indices 0, 2, 4, …
    const std::size_t m = (module_angles.size() + 1) / 2;
    double body = 0;
    for (std::size_t l = 2; l <= m; ++l)
        body += module_angles[2 * (l - 1)] * static_cast<double>(m - l + 1) / static_cast<double>(m);
    const double sweep = s.amplitude_rad * std::sin(2 * pi * s.frequency_hz * t_s + s.phase_rad);
    return -sweep - body;
}

}  // namespace neuroloop::motor
