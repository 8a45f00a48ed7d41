// Receptor time courses after one spike of weight w, against their closed forms:
//   alpha  g(t) = w (t/τ) e^{1 − t/τ}            (peak w at t = τ)
//   dual   g(t) = w N (e^{−t/τ} − e^{−t/τ_r})     (peak w at t_p = τ τ_r/(τ − τ_r) ln(τ/τ_r))
// and a current receptor, which depolarises without a reversal potential.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {
// src fires in step 0; its spike reaches dst's receptor in step 10 (delay 1 ms) and acts from
// the end of that step, so dst's g at the end of step 10 + k shows the time course at t = k·dt
std::string network(const std::string& receptor, const std::string& weight) {
    return R"(
dt_ms: 0.1
populations:
  - {name: src, size: 1, model: lif_cond, integrator: euler}
  - name: dst
    size: 1
    model: lif_cond
    receptors: [)" + receptor + R"(]
projections:
  - {from: src, to: dst, receptor: r, rule: one_to_one, )" + weight + R"(, delay_ms: 1}
stimuli:
  - {target: src, kind: step, amplitude_nA: 40, start_ms: 0, stop_ms: 0.1}
)";
}

// g of dst after each step following the arrival
std::vector<double> time_course(const std::string& receptor, const std::string& weight, int steps) {
    brain_run b(network(receptor, weight));
    b.steps(11);  // up to and including the arrival step
    std::vector<double> g{b.state.populations[1].g[0]};
    for (int k = 0; k < steps; ++k) {
        b.steps(1);
        g.push_back(b.state.populations[1].g[0]);
    }
    return g;
}
}  // namespace

TEST(receptors, alpha_follows_its_closed_form_and_peaks_at_tau) {
    const double w = 4, tau = 2, dt = 0.1;
    const auto g = time_course("{name: r, kind: alpha, tau_ms: 2, e_rev_mV: 0}", "weight_nS: 4", 100);
    for (std::size_t k = 0; k < g.size(); ++k) {
        const double t = static_cast<double>(k) * dt;
        ASSERT_NEAR(g[k], w * t / tau * std::exp(1 - t / tau), 1e-9) << "t = " << t;
    }
    EXPECT_NEAR(g[20], w, 1e-9);  // the peak, at t = τ
}

TEST(receptors, dual_exponential_follows_its_closed_form_with_peak_w) {
    const double w = 3, tau = 5, tau_r = 0.5, dt = 0.1;
    const auto g = time_course("{name: r, kind: dual_exponential, tau_ms: 5, tau_rise_ms: 0.5, e_rev_mV: 0}", "weight_nS: 3", 200);
    const double t_peak = tau * tau_r / (tau - tau_r) * std::log(tau / tau_r);
    const double norm = 1 / (std::exp(-t_peak / tau) - std::exp(-t_peak / tau_r));
    double peak = 0;
    for (std::size_t k = 0; k < g.size(); ++k) {
        const double t = static_cast<double>(k) * dt;
        ASSERT_NEAR(g[k], w * norm * (std::exp(-t / tau) - std::exp(-t / tau_r)), 1e-9) << "t = " << t;
        peak = std::max(peak, g[k]);
    }
    EXPECT_NEAR(peak, w, 0.01);  // sampled every 0.1 ms near t_peak = 1.28 ms
}

TEST(receptors, current_receptor_depolarises_and_needs_weight_pA) {
    brain_run b(network("{name: r, kind: exponential, tau_ms: 5}", "weight_pA: 200"));
    b.steps(11);
    EXPECT_DOUBLE_EQ(b.state.populations[1].g[0], 200.0);  // a current [pA]
    b.steps(20);
    EXPECT_GT(b.var("dst", "v", 0), -60.0);
    try {
        brain_run bad(network("{name: r, kind: exponential, tau_ms: 5}", "weight_nS: 2"));
        FAIL() << "a conductance weight onto a current receptor must be rejected";
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("receptor 'r' of 'dst' is a current"), std::string::npos) << e.what();
    }
}

TEST(receptors, dual_exponential_needs_a_faster_rise) {
    EXPECT_THROW(brain_run(network("{name: r, kind: dual_exponential, tau_ms: 1, tau_rise_ms: 2, e_rev_mV: 0}", "weight_nS: 1")),
                 neuroloop::core::input_error);
}
