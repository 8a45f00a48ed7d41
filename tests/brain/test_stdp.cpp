// Pair-based STDP: one pre and one post spike at chosen times change the weight by the
// closed-form amount; weights stay within their bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// src and dst each fire once per 40 nA pulse; the plastic synapse is a weak current so it cannot
// make dst fire by itself
std::string pair(double t_pre, double t_post, const std::string& rule, double w0, int repeats = 1) {
    std::string stim;
    for (int k = 0; k < repeats; ++k) {
        const double off = 100.0 * k;
        stim += "  - {target: src, kind: step, amplitude_nA: 40, start_ms: " + std::to_string(t_pre + off) + ", stop_ms: " + std::to_string(t_pre + off + 0.1) + "}\n";
        stim += "  - {target: dst, kind: step, amplitude_nA: 40, start_ms: " + std::to_string(t_post + off) + ", stop_ms: " + std::to_string(t_post + off + 0.1) + "}\n";
    }
    return R"(
dt_ms: 0.1
populations:
  - {name: src, size: 1, model: lif_cond, integrator: euler, params: {t_ref_ms: 1}}
  - {name: dst, size: 1, model: lif_cond, integrator: euler, params: {t_ref_ms: 1}, receptors: [{name: r, tau_ms: 2}]}
projections:
  - {from: src, to: dst, receptor: r, rule: one_to_one, weight_pA: )" + std::to_string(w0) + R"(,
     stdp: {rule: )" + rule + R"(, a_plus: 0.1, a_minus: 0.12, tau_plus_ms: 20, tau_minus_ms: 30, w_min_pA: 0, w_max_pA: 10}}
stimuli:
)" + stim;
}

float weight_after(const std::string& yaml, double ms) {
    brain_run b(yaml);
    b.steps(static_cast<std::uint64_t>(std::llround(ms / 0.1)));
    return b.state.weights.at(0);
}

}  // namespace

TEST(stdp, pre_before_post_potentiates_additively) {
    const double w = weight_after(pair(10, 15, "additive", 2), 50);
    EXPECT_NEAR(w, 2 + 0.1 * 10 * std::exp(-5.0 / 20), 1e-5);
}

TEST(stdp, post_before_pre_depresses_additively) {
    const double w = weight_after(pair(15, 10, "additive", 2), 50);
    EXPECT_NEAR(w, 2 - 0.12 * 10 * std::exp(-5.0 / 30), 1e-5);
}

TEST(stdp, multiplicative_scales_with_the_distance_to_the_bounds) {
    EXPECT_NEAR(weight_after(pair(10, 15, "multiplicative", 2), 50), 2 + 0.1 * (10 - 2) * std::exp(-5.0 / 20), 1e-5);
    EXPECT_NEAR(weight_after(pair(15, 10, "multiplicative", 2), 50), 2 - 0.12 * 2 * std::exp(-5.0 / 30), 1e-5);
}

TEST(stdp, repeated_pairing_saturates_at_the_bounds) {
    EXPECT_FLOAT_EQ(weight_after(pair(10, 12, "additive", 9, 20), 2000), 10.0f);
    EXPECT_FLOAT_EQ(weight_after(pair(12, 10, "additive", 1, 20), 2000), 0.0f);
}

TEST(stdp, plastic_weights_change_what_is_delivered) {
    // after potentiation the same presynaptic spike injects more current
    brain_run b(pair(10, 15, "additive", 2) + "  - {target: src, kind: step, amplitude_nA: 40, start_ms: 60, stop_ms: 60.1}\n");
    b.steps(602);  // the second pre spike (step 600) acts in step 601
    EXPECT_NEAR(b.state.populations[1].g[0], 2 + 0.1 * 10 * std::exp(-5.0 / 20), 1e-5);
}

TEST(stdp, reward_modulated_changes_wait_for_the_reward) {
    std::string yaml = pair(10, 15, "additive", 2);
    yaml.replace(yaml.find("w_min_pA: 0"), 11, "w_min_pA: 0, reward_modulated: true, tau_elig_ms: 200, learning_rate: 0.5");
    brain_run b(yaml);
    b.steps(1150);  // to t = 115 ms
    EXPECT_FLOAT_EQ(b.state.weights.at(0), 2.0f);  // the pairing only made the synapse eligible
    neuroloop::brain::apply_reward(b.model, b.state, 2.0);
    // eligibility A+ w_max e^{−5/20} set at 15 ms, decayed over 100 ms
    const double e = 0.1 * 10 * std::exp(-5.0 / 20) * std::exp(-100.0 / 200);
    EXPECT_NEAR(b.state.weights.at(0), 2 + 0.5 * 2.0 * e, 1e-5);
}
