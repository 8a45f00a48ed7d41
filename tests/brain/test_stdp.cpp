// Pair-based STDP: one pre and one post spike at chosen times change the weight by the
// closed-form amount; weights stay within their bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// brains/reference/stdp_pair.yaml with other spike times, rule and initial weight: src and dst
// each fire once per 40 nA pulse; the plastic synapse is a weak current so it cannot make dst
// fire by itself
neuroloop::brain::brain_spec pair(double t_pre, double t_post, const std::string& rule, double w0, int repeats = 1) {
    auto spec = neuroloop::test::reference_brain("stdp_pair");
    spec.projections[0].weight.a = w0;
    spec.projections[0].stdp->multiplicative = rule == "multiplicative";
    const auto pre = spec.stimuli[0], post = spec.stimuli[1];
    spec.stimuli.clear();
    for (int k = 0; k < repeats; ++k) {
        for (auto [st, t] : {std::pair{pre, t_pre}, std::pair{post, t_post}}) {
            st.name = "pulse_" + std::to_string(spec.stimuli.size());
            st.start_ms = t + 100.0 * k;
            st.stop_ms = st.start_ms + 0.1;
            spec.stimuli.push_back(st);
        }
    }
    return spec;
}

float weight_after(const neuroloop::brain::brain_spec& spec, double ms) {
    brain_run b(spec);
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
    auto spec = pair(10, 15, "additive", 2);
    auto again = spec.stimuli[0];
    again.name = "again";
    again.start_ms = 60;
    again.stop_ms = 60.1;
    spec.stimuli.push_back(again);
    brain_run b(spec);
    b.steps(602);  // the second pre spike (step 600) acts in step 601
    EXPECT_NEAR(b.state.populations[1].g[0], 2 + 0.1 * 10 * std::exp(-5.0 / 20), 1e-5);
}

TEST(stdp, reward_modulated_changes_wait_for_the_reward) {
    auto spec = pair(10, 15, "additive", 2);
    spec.projections[0].stdp->reward_modulated = true;
    spec.projections[0].stdp->tau_elig_ms = 200;
    spec.projections[0].stdp->learning_rate = 0.5;
    brain_run b(spec);
    b.steps(1150);  // to t = 115 ms
    EXPECT_FLOAT_EQ(b.state.weights.at(0), 2.0f);  // the pairing only made the synapse eligible
    neuroloop::brain::apply_reward(b.model, b.state, 2.0);
    // eligibility A+ w_max e^{−5/20} set at 15 ms, decayed over 100 ms
    const double e = 0.1 * 10 * std::exp(-5.0 / 20) * std::exp(-100.0 / 200);
    EXPECT_NEAR(b.state.weights.at(0), 2 + 0.5 * 2.0 * e, 1e-5);
}
