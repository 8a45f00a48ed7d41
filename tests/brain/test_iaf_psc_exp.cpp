#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// one spike at 1 ms from a generator, 87.8 pA onto a neuron at rest (NEST's microcircuit synapse)
const char* single_psp = R"(
dt_ms: 0.1
populations:
  - {name: source, size: 1, model: spike_generator, spike_times_ms: [[1.0]]}
  - name: cell
    size: 1
    model: iaf_psc_exp
    params: {C_pF: 250, tau_m_ms: 10, E_L_mV: -65}
    receptors: [{name: exc, tau_ms: 0.5}]
projections:
  - {from: source, to: cell, receptor: exc, rule: all_to_all, weight_pA: 87.8, delay_ms: 0.1}
)";

// a Poisson source and a Poisson background onto neurons that never fire: the free membrane
// potential, whose mean and variance Campbell's theorem gives
std::string shot_noise(double scale) {
    return R"(
dt_ms: 0.1
scale: )" + std::to_string(scale) + R"(
populations:
  - {name: source, size: 400, model: poisson, params: {rate_hz: 20}}
  - name: cell
    size: 400
    model: iaf_psc_exp
    params: {C_pF: 250, tau_m_ms: 10, E_L_mV: -65, V_th_mV: 1000, bg_rate_hz: 1000, bg_weight_pA: 50, bg_tau_ms: 2}
    receptors: [{name: exc, tau_ms: 2}]
    init: {v: -54.6}
projections:
  - {from: source, to: cell, receptor: exc, rule: fixed_indegree, indegree: 40, weight_pA: 100, delay_ms: 1}
)";
}

}  // namespace

TEST(iaf_psc_exp, a_single_psc_follows_the_exact_psp) {
    brain_run r(single_psp);
    // the generator fires in step 10; delivered one step later, the current enters at the end of
    // step 11 (NEST's order), i.e. from t0 = 1.2 ms
    const double tau_m = 10, tau_s = 0.5, c = 250, t0 = 1.2;
    const double w = static_cast<double>(87.8f);  // weights are stored as float
    double peak = 0;
    for (int k = 0; k < 100; ++k) {
        r.steps(1);
        const double t = (k + 1) * 0.1;  // end of step k
        const double expected = t <= t0 + 1e-9 ? 0 : w * tau_m * tau_s / (c * (tau_m - tau_s)) * (std::exp(-(t - t0) / tau_m) - std::exp(-(t - t0) / tau_s));
        ASSERT_NEAR(r.var("cell", "v", 0) + 65, expected, 1e-12) << "t = " << t;
        peak = std::max(peak, expected);
    }
    // NEST's microcircuit converts a 0.15 mV PSP into 87.81 pA with this kernel's peak
    EXPECT_NEAR(peak, 0.15, 0.0005);
}

TEST(iaf_psc_exp, scaling_keeps_the_free_membrane_potentials_mean_and_variance) {
    // mean input: K ν w τ_s + ν_bg w_bg τ_s = 40·20·100·2e-3 + 1000·50·2e-3 = 260 pA → 10.4 mV;
    // variance Σ rate (w/C)² (τ_m τ_s / (τ_m − τ_s))² (τ_m/2 + τ_s/2 − 2 τ_m τ_s/(τ_m + τ_s)) = 2.8 mV²
    // at scale 1, and again at 0.25, where K = 10, w = 200, ν_bg = 250, w_bg = 100 and DC 130 pA
    const double expected_mean = 10.4, expected_var = 2.8;
    for (const double scale : {1.0, 0.25}) {
        brain_run r(shot_noise(scale), 1, 7);
        r.steps(500);  // the membrane settles
        const std::size_t n = r.model.populations[1].size;
        double sum = 0, ss = 0;
        std::size_t count = 0;
        for (int k = 0; k < 20000; ++k) {
            r.steps(1);
            if (k % 10) continue;
            for (std::size_t i = 0; i < n; ++i) {
                const double dv = r.var("cell", "v", i) + 65;
                sum += dv, ss += dv * dv, ++count;
            }
        }
        const double mean = sum / static_cast<double>(count), var = ss / static_cast<double>(count) - mean * mean;
        // the sources' realised rate over 2 s is off by ~1/√(N ν T) (1.6 % of 160 pA at scale 0.25),
        // so 0.3 mV; a missing DC would cost 5.2 mV
        EXPECT_NEAR(mean, expected_mean, 0.3) << "scale " << scale;
        EXPECT_NEAR(var, expected_var, 0.15 * expected_var) << "scale " << scale;
    }
}

TEST(iaf_psc_exp, the_scale_compensates_with_the_documented_dc) {
    const auto m = brain_run::build(shot_noise(0.25), 1);
    EXPECT_EQ(m.populations[1].size, 100u);
    const int dc = m.find_stimulus("scale_dc.cell");
    ASSERT_GE(dc, 0);
    // (1 − √s)(K w ν τ_s + w_bg ν_bg τ_s) = 0.5 (160 + 100) pA
    EXPECT_NEAR(m.stimuli[static_cast<std::size_t>(dc)].amplitude_pA, 130, 1e-9);
    EXPECT_EQ(m.synapses.size(), 100u * 10u);
    EXPECT_FLOAT_EQ(m.synapses.weight[0], 200.0f);
}

TEST(iaf_psc_exp, takes_only_exponential_or_alpha_current_receptors) {
    try {
        brain_run::build(R"(
dt_ms: 0.1
populations:
  - name: cell
    size: 1
    model: iaf_psc_exp
    receptors: [{name: exc, tau_ms: 0.5, e_rev_mV: 0}]
)", 1);
        FAIL();
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("brain.yaml:7:17"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("exponential or alpha current receptors"), std::string::npos) << e.what();
    }
}

TEST(iaf_psc_exp, a_scaled_brain_needs_the_rates_it_compensates_for) {
    try {
        brain_run::build(R"(
dt_ms: 0.1
scale: 0.5
populations:
  - {name: a, size: 10, model: iaf_psc_exp, receptors: [{name: e, tau_ms: 0.5}]}
projections:
  - {from: a, to: a, receptor: e, rule: fixed_indegree, indegree: 4, weight_pA: 10}
)", 1);
        FAIL();
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("brain.yaml:5:5"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("mean_rate_hz"), std::string::npos) << e.what();
    }
}

namespace {

// v of a leaky membrane after one alpha current w (t/τ_s) e^{1 − t/τ_s} from t = 0, in closed form
double alpha_psp(double t, double w, double tau_s, double tau_m, double c) {
    const double a = 1 / tau_s - 1 / tau_m;
    return w * std::exp(1.0) / tau_s / c * std::exp(-t / tau_m) * (1 - std::exp(-a * t) * (1 + a * t)) / (a * a);
}

TEST(iaf_psc_exp, an_alpha_current_moves_v_exactly_as_its_closed_form) {
    brain_run b(R"(
dt_ms: 0.1
populations:
  - {name: source, size: 1, model: spike_generator, spike_times_ms: [[1.0]]}
  - name: cell
    size: 1
    model: iaf_psc_exp
    params: {C_pF: 250, tau_m_ms: 10, E_L_mV: 0, V_th_mV: 1000, V_reset_mV: 0}
    receptors: [{name: exc, kind: alpha, tau_ms: 0.5}]
projections:
  - {from: source, to: cell, receptor: exc, rule: all_to_all, weight_pA: 100, delay_ms: 0.1}
)");
    std::vector<double> v;
    for (int k = 0; k < 300; ++k) {
        b.steps(1);
        v.push_back(b.var("cell", "v", 0));
    }
    // the spike of step 10 arrives after its one-step delay, at the end of step 11: v moves from there
    const double t0 = 1.2;
    double peak = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        const double t = static_cast<double>(k + 1) * 0.1 - t0;  // v[k] is v at the end of step k
        EXPECT_NEAR(v[k], t <= 0 ? 0.0 : alpha_psp(t, 100, 0.5, 10, 250), 1e-12) << "step " << k;
        peak = std::max(peak, v[k]);
    }
    EXPECT_GT(peak, 0.1);
}

}  // namespace
