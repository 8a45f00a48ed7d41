// Single conductance LIF neurons under a current step, against the analytic solution
// v(t) = E_L + (I/g_L)(1 − e^{−t/τ}), τ = C/g_L = 20 ms.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {
std::string one_neuron(const std::string& integrator, double amplitude_nA) {
    return R"(
dt_ms: 0.1
populations:
  - name: n
    size: 1
    model: lif_cond
    integrator: )" + integrator + R"(
    params: {C_pF: 200, g_L_nS: 10, E_L_mV: -60, V_th_mV: -50, V_reset_mV: -60, t_ref_ms: 5}
stimuli:
  - {target: n, kind: step, amplitude_nA: )" + std::to_string(amplitude_nA) + R"(, start_ms: 0}
)";
}
double analytic_v(double t_ms, double i_nA) { return -60 + i_nA * 1000 / 10 * (1 - std::exp(-t_ms / 20)); }
}  // namespace

TEST(lif_cond, exponential_euler_is_exact_below_threshold) {
    brain_run b(one_neuron("exponential_euler", 0.05));
    for (int k = 1; k <= 10; ++k) {
        b.steps(100);
        EXPECT_NEAR(b.var("n", "v", 0), analytic_v(10.0 * k, 0.05), 1e-9) << "t = " << 10 * k << " ms";
    }
    EXPECT_TRUE(b.spikes.empty());
}

TEST(lif_cond, forward_euler_converges_at_first_order) {
    // global error of forward Euler ~ dt · max|v''| · t / 2; at dt = 0.1 ms, t <= 100 ms: < 0.02 mV
    brain_run b(one_neuron("euler", 0.05));
    double worst = 0;
    for (int k = 1; k <= 10; ++k) {
        b.steps(100);
        worst = std::max(worst, std::abs(b.var("n", "v", 0) - analytic_v(10.0 * k, 0.05)));
    }
    EXPECT_LT(worst, 0.02);
    EXPECT_GT(worst, 1e-6);  // it is an approximation: an exact result here would mean the wrong scheme ran
}

TEST(lif_cond, first_spike_and_interval_match_the_analytic_times) {
    // I = 0.25 nA: v_inf = −35 mV; threshold −50 mV is crossed at t* = τ ln(25/15)
    const double t_star = 20 * std::log(25.0 / 15.0), dt = 0.1;
    brain_run b(one_neuron("exponential_euler", 0.25));
    b.steps(1000);
    ASSERT_GE(b.spikes.size(), 3u);
    // a spike is stamped with the start of the step in which v crosses
    const double t0 = static_cast<double>(b.spikes[0].step) * dt;
    EXPECT_GE(t0, t_star - dt - 1e-9);
    EXPECT_LE(t0, t_star + 1e-9);
    for (std::size_t k = 1; k < b.spikes.size(); ++k) {
        const double isi = static_cast<double>(b.spikes[k].step - b.spikes[k - 1].step) * dt;
        EXPECT_NEAR(isi, 5 + t_star, dt) << "interval " << k;  // refractory 5 ms, then the same climb
    }
}

TEST(lif_cond, unknown_integrator_is_an_input_error_at_its_line) {
    try {
        brain_run b(one_neuron("rk4", 0.1));
        FAIL() << "expected an input_error";
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find(":7:17: unknown integrator 'rk4'"), std::string::npos) << e.what();
    }
}

TEST(leaky_integrator, charges_exactly_and_never_spikes) {
    // τ = C/g_L = 20 ms; 1 nA onto 10 nS settles 100 mV above E_L = 0
    brain_run b(R"(
dt_ms: 0.1
populations:
  - {name: m, size: 1, model: leaky_integrator}
stimuli:
  - {target: m, kind: step, amplitude_nA: 1}
)");
    b.steps(200);
    EXPECT_NEAR(b.var("m", "v", 0), 100 * (1 - std::exp(-20.0 / 20)), 1e-9);
    b.steps(2000);
    EXPECT_NEAR(b.var("m", "v", 0), 100 * (1 - std::exp(-220.0 / 20)), 1e-9);
    EXPECT_TRUE(b.spikes.empty());
}
