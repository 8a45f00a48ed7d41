// The chain CPG against the analytic solutions of its linear equations (seed 001, eqs. 2–5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "neuroloop/motor/chain_cpg.hpp"

using neuroloop::motor::chain_cpg;

namespace {
constexpr double dt = 1e-3;

// r(t) of r̈ = a[a/4 (R − r) − ṙ] from r(0) = e0 + R, ṙ(0) = v0: the error decays as
// (e0 + (v0 + a/2 e0) t) e^{−a t/2}
double critically_damped(double target, double e0, double v0, double a, double t) {
    return target + (e0 + (v0 + a / 2 * e0) * t) * std::exp(-a * t / 2);
}

// ‖DΦ − Θ‖ and its largest element
double lag_error_norm(const chain_cpg& c) {
    double s = 0;
    for (std::size_t i = 0; i + 1 < c.units(); ++i) {
        const double e = c.phase(i + 1) - c.phase(i) - c.targets().phase_lag_rad[i];
        s += e * e;
    }
    return std::sqrt(s);
}
}  // namespace

TEST(ChainCpg, amplitude_follows_the_critically_damped_response) {
    const double a = 10;
    chain_cpg c(3, a, 5);
    const std::vector<double> target = {0.5, 1.0, -0.3};
    for (std::size_t i = 0; i < 3; ++i) c.set_amplitude(i, target[i]);
    for (int k = 1; k <= 3000; ++k) {
        c.step(dt);
        if (k % 25) continue;
        const double t = k * dt;
        for (std::size_t i = 0; i < 3; ++i) {
            // R − R(1 + a t/2) e^{−a t/2}
            const double expected = target[i] - target[i] * (1 + a * t / 2) * std::exp(-a * t / 2);
            ASSERT_NEAR(c.amplitude(i), expected, 1e-6 * std::abs(target[i])) << "unit " << i << " t " << t;
        }
    }
}

TEST(ChainCpg, bias_follows_a_target_changed_mid_run) {
    const double a = 8, c1 = 0.4, c2 = -0.2, t1 = 0.7;
    chain_cpg c(2, a, 5);
    c.set_bias(0, c1);
    c.set_bias(1, c1);
    const int k1 = 700;
    for (int k = 1; k <= 4000; ++k) {
        if (k == k1 + 1) c.set_bias(0, c2);  // unit 1 keeps c1 as a control
        c.step(dt);
        const double t = k * dt;
        double expected = critically_damped(c1, -c1, 0, a, t);
        if (k > k1) {
            // the state at t1 from the first leg, then a new target
            const double at = critically_damped(c1, -c1, 0, a, t1);
            const double rate = c1 * a * a / 4 * t1 * std::exp(-a * t1 / 2);
            expected = critically_damped(c2, at - c2, rate, a, t - t1);
        }
        ASSERT_NEAR(c.bias(0), expected, 1e-6 * std::abs(c1)) << "t " << t;
        ASSERT_NEAR(c.bias(1), critically_damped(c1, -c1, 0, a, t), 1e-6 * std::abs(c1)) << "t " << t;
    }
    EXPECT_NEAR(c.bias(0), c2, 1e-3);
}

TEST(ChainCpg, phase_lags_converge_at_the_slowest_chain_rate) {
    const std::size_t n = 8;
    const double mu = 5;
    chain_cpg c(n, 10, mu);
    for (std::size_t i = 0; i < n; ++i) c.set_frequency(i, 2);
    for (std::size_t i = 0; i + 1 < n; ++i) c.set_phase_lag(i, 0.3 * static_cast<double>(i) - 1);
    const std::vector<double> phi0 = {0.4, -1.2, 2.5, 0.1, -0.7, 1.9, -2.2, 0.8};
    c.set_phases(phi0);
    double sum0 = 0;
    for (double p : phi0) sum0 += p;

    double e6 = 0, e10 = 0;
    for (int k = 1; k <= 25000; ++k) {
        c.step(dt);
        if (k == 6000) e6 = lag_error_norm(c);
        if (k == 10000) e10 = lag_error_norm(c);
    }
    const double rate = std::log(e6 / e10) / 4.0;
    const double lambda1 = mu * 2 * (1 - std::cos(std::numbers::pi / static_cast<double>(n)));
    EXPECT_NEAR(rate, lambda1, 0.02 * lambda1);
    for (std::size_t i = 0; i + 1 < n; ++i)
        EXPECT_NEAR(c.phase(i + 1) - c.phase(i), c.targets().phase_lag_rad[i], 1e-6) << "link " << i;
    // the coupling only redistributes phase: the mean runs at the mean frequency
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += c.phase(i);
    EXPECT_NEAR(sum, sum0 + static_cast<double>(n) * 2 * 25.0, 1e-6);
}

TEST(ChainCpg, phase_velocity_follows_a_new_frequency) {
    const std::size_t n = 5;
    chain_cpg c(n, 10, 5);
    for (std::size_t i = 0; i < n; ++i) c.set_frequency(i, 1);
    for (std::size_t i = 0; i + 1 < n; ++i) c.set_phase_lag(i, 0.5);
    for (int k = 0; k < 15000; ++k) c.step(dt);
    for (std::size_t i = 0; i < n; ++i) c.set_frequency(i, 3);
    for (int k = 0; k < 500; ++k) c.step(dt);
    std::vector<double> before(n);
    for (std::size_t i = 0; i < n; ++i) before[i] = c.phase(i);
    c.step(dt);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR((c.phase(i) - before[i]) / dt, 3, 1e-6) << "unit " << i;
        EXPECT_NEAR(c.phase_velocity(i), 3, 1e-6) << "unit " << i;
    }
    // one unit faster than the rest: the coupled chain settles on the mean frequency
    c.set_frequency(2, 4);
    for (int k = 0; k < 20000; ++k) c.step(dt);
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(c.phase_velocity(i), 3.2, 1e-6) << "unit " << i;
}

TEST(ChainCpg, output_does_not_jump_when_targets_change) {
    const std::size_t n = 4;
    chain_cpg c(n, 10, 5);
    for (std::size_t i = 0; i < n; ++i) c.set_amplitude(i, 0.5), c.set_bias(i, 0.1), c.set_frequency(i, 2);
    for (std::size_t i = 0; i + 1 < n; ++i) c.set_phase_lag(i, 0.8);
    for (int k = 0; k < 1500; ++k) c.step(dt);

    std::vector<double> prev(c.outputs().begin(), c.outputs().end()), step_before(n);
    c.step(dt);
    for (std::size_t i = 0; i < n; ++i) step_before[i] = c.output(i) - prev[i], prev[i] = c.output(i);

    for (std::size_t i = 0; i < n; ++i) c.set_amplitude(i, 1.2), c.set_bias(i, -0.4), c.set_frequency(i, 4);
    for (std::size_t i = 0; i + 1 < n; ++i) c.set_phase_lag(i, -0.6);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(c.output(i), prev[i]) << "setting targets moved the output";
    c.step(dt);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_LT(std::abs(c.output(i) - prev[i] - step_before[i]), 5e-3) << "unit " << i << ": the output jumped";

    // and the new targets are reached
    for (int k = 0; k < 20000; ++k) c.step(dt);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR(c.amplitude(i), 1.2, 1e-9);
        EXPECT_NEAR(c.bias(i), -0.4, 1e-9);
    }
    for (std::size_t i = 0; i + 1 < n; ++i) EXPECT_NEAR(c.phase(i + 1) - c.phase(i), -0.6, 1e-6);
}

TEST(ChainCpg, rejects_malformed_targets) {
    chain_cpg c(3);
    neuroloop::motor::cpg_targets t;
    t.amplitude_rad = {1, 1, 1};
    t.bias_rad = {0, 0, 0};
    t.frequency_rad_s = {1, 1, 1};
    t.phase_lag_rad = {0.1, 0.2, 0.3};  // one too many
    EXPECT_THROW(c.set_targets(t), std::invalid_argument);
    t.phase_lag_rad.pop_back();
    EXPECT_NO_THROW(c.set_targets(t));
    EXPECT_EQ(c.targets().phase_lag_rad[1], 0.2);
    EXPECT_THROW(c.set_phase_lag(2, 0.1), std::out_of_range);
    EXPECT_THROW(chain_cpg(0), std::invalid_argument);
}
