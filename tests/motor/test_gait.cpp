// The gait equation (seed 001, eq. 7, Table II), the CPG that reproduces it, and head scanning.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "neuroloop/motor/chain_cpg.hpp"
#include "neuroloop/motor/gait.hpp"

using namespace neuroloop::motor;

namespace {
constexpr double pi = std::numbers::pi;

// largest |x_i − α(i+1, t)| over `seconds` of stepping
double max_gait_error(chain_cpg& c, const gait_params& g, double& t, double seconds) {
    double worst = 0;
    const int steps = static_cast<int>(std::lround(seconds / 1e-3));
    for (int k = 0; k < steps; ++k) {
        c.step(1e-3);
        t += 1e-3;
        for (int n = 1; n <= g.modules; ++n)
            worst = std::max(worst, std::abs(c.output(static_cast<std::size_t>(n - 1)) - gait_angle(g, n, t)));
    }
    return worst;
}

// starts a CPG near the gait: settled phase lags disturbed by a zero-mean wave, amplitudes 0
chain_cpg disturbed_cpg(const gait_params& g) {
    chain_cpg c(static_cast<std::size_t>(g.modules));
    c.set_targets(gait_cpg_targets(g, 0));
    auto phi = gait_phases(g, 0);
    for (std::size_t i = 0; i < phi.size(); ++i) phi[i] += 0.3 * std::cos(2 * pi * static_cast<double>(i) / static_cast<double>(phi.size()));
    c.set_phases(phi);
    return c;
}
}  // namespace

TEST(Gait, slithering_angles_match_eq7_by_hand) {
    const auto g = slithering(16);
    // n = 3, lateral: P = 3/16·0.7 + 0.3 = 0.43125, Ω = 1.75·2/16·π, α = P·60°·sin(3Ω + 1·2 + δ), δ = π/2
    EXPECT_NEAR(gait_angle(g, 3, 2.0), -0.2735629166398651, 1e-12);
    // n = 6, dorsal: P = 0.5625, Ω = 3.5·2/16·π, α = P·40°·sin(6Ω + 2·0.7)
    EXPECT_NEAR(gait_angle(g, 6, 0.7), -0.0864276174425843, 1e-12);
    // n = 16, dorsal: P = 1, α = 40°·sin(7π + 0.6)
    EXPECT_NEAR(gait_angle(g, 16, 0.3), -0.3941948102939144, 1e-12);
}

TEST(Gait, rolling_planes_are_a_quarter_period_apart) {
    const auto g = rolling(13);
    // Ω = 0, P = 1: dorsal 40°·sin(π t), lateral 40°·sin(π t + π/2)
    EXPECT_NEAR(gait_angle(g, 4, 0.1), 0.21573455985838513, 1e-12);
    EXPECT_NEAR(gait_angle(g, 5, 0.1), 0.6639627032759013, 1e-12);
    EXPECT_NEAR(gait_angle(g, 2, 0.5), 40 * pi / 180, 1e-12);
    EXPECT_NEAR(gait_angle(g, 13, 0.5), 0, 1e-12);
}

TEST(Gait, every_parameter_enters_eq7) {
    gait_params g;
    g.modules = 10;
    g.amplitude_odd_rad = 0.5;
    g.offset_odd_rad = 0.1;
    g.cycles_odd = 1;
    g.w = 0.25;
    g.omega_odd_rad_s = 3;
    g.delta_rad = 0.4;
    g.y = 0.8;
    g.z = 0.7;
    // n = 9: P = clamp(0.63 + 0.8) = 1, α = 0.1 + 0.5·sin((0.25 + 0.2)π·9 + 4.5 + 0.4)
    EXPECT_NEAR(gait_angle(g, 9, 1.5), -0.3705900139711392, 1e-12);
    EXPECT_NEAR(amplitude_scale(g, 1), 0.87, 1e-12);
    EXPECT_EQ(amplitude_scale(g, 9), 1.0);
    g.y = -0.5;
    g.z = 1;
    EXPECT_EQ(amplitude_scale(g, 2), 0.0);
    EXPECT_NEAR(amplitude_scale(g, 8), 0.3, 1e-12);
    EXPECT_THROW(gait_angle(g, 0, 0), std::invalid_argument);
    EXPECT_THROW(gait_angle(g, 11, 0), std::invalid_argument);
}

TEST(Gait, cpg_targets_reproduce_the_gait_phase_differences) {
    const auto g = slithering(16);
    const auto t = gait_cpg_targets(g, 1.3);
    ASSERT_EQ(t.phase_lag_rad.size(), 15u);
    for (int n = 1; n < 16; ++n) {
        const auto i = static_cast<std::size_t>(n - 1);
        const double d = gait_phase(g, n + 1, 1.3) - gait_phase(g, n, 1.3);
        EXPECT_NEAR(std::remainder(t.phase_lag_rad[i] - d, 2 * pi), 0, 1e-12) << "link " << n;
        EXPECT_LE(std::abs(t.phase_lag_rad[i]), pi + 1e-12);
        // lateral → dorsal links drift by ω_even − ω_odd = +1 rad/s, dorsal → lateral by −1
        EXPECT_EQ(t.phase_lag_rate_rad_s[i], n % 2 ? 1.0 : -1.0);
    }
    EXPECT_NEAR(t.amplitude_rad[15], 40 * pi / 180, 1e-12);
    EXPECT_NEAR(t.amplitude_rad[0], (0.7 / 16 + 0.3) * 60 * pi / 180, 1e-12);
}

TEST(Gait, cpg_converges_to_the_slithering_gait) {
    const auto g = slithering(16);
    auto c = disturbed_cpg(g);
    double t = 0;
    EXPECT_GT(max_gait_error(c, g, t, 0.5), 0.05);  // far off while amplitudes and lags settle
    max_gait_error(c, g, t, 60);
    EXPECT_LT(max_gait_error(c, g, t, 2), 1e-3);
}

TEST(Gait, cpg_converges_to_the_rolling_gait) {
    const auto g = rolling(13);
    auto c = disturbed_cpg(g);
    double t = 0;
    max_gait_error(c, g, t, 30);
    EXPECT_LT(max_gait_error(c, g, t, 2), 1e-3);
}

TEST(Gait, cpg_from_rest_keeps_its_mean_phase) {
    // no set_phases: the shape converges, shifted by the mean of the phases it started from
    const auto g = slithering(12);
    chain_cpg c(12);
    c.set_targets(gait_cpg_targets(g, 0));
    const auto phi0 = gait_phases(g, 0);
    double shift = 0;
    for (double p : phi0) shift -= p / 12;
    for (int k = 0; k < 60000; ++k) c.step(1e-3);
    const double t = 60;
    const auto targets = gait_cpg_targets(g, 0);
    for (int n = 1; n <= 12; ++n) {
        const auto i = static_cast<std::size_t>(n - 1);
        const double expected = targets.bias_rad[i] + targets.amplitude_rad[i] * std::sin(gait_phase(g, n, t) + shift);
        EXPECT_NEAR(c.output(i), expected, 1e-3) << "module " << n;
    }
}

TEST(Gait, head_scan_holds_the_head_on_the_mean_body_heading) {
    const auto g = slithering(13);
    const head_scan_params scan{0.8, 0.25, 0.3};
    double worst_uncompensated = 0;
    for (double t = 0; t < 8; t += 0.37) {
        std::vector<double> q(13);
        for (int n = 1; n <= 13; ++n) q[static_cast<std::size_t>(n - 1)] = gait_angle(g, n, t);
        q[0] = head_scan_angle(scan, t, q);
        // walk the lateral joints tail-wards: each turns the link behind it by +q
        double heading = 0, sum = 0;  // the head's heading is 0
        int links = 0;
        for (std::size_t j = 0; j < q.size(); j += 2) heading += q[j], sum += heading, ++links;
        const double sweep = 0.8 * std::sin(2 * pi * 0.25 * t + 0.3);
        EXPECT_NEAR(0 - sum / links, sweep, 1e-12) << "t " << t;
        // the sweep alone would leave the body wave on the head
        worst_uncompensated = std::max(worst_uncompensated, std::abs(-(sum - links * (q[0] + sweep)) / links - sweep));
    }
    EXPECT_GT(worst_uncompensated, 0.05);
}
