// An exponential conductance synapse: one spike, a delay, a jump of w, decay e^{−t/τ}.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {
// src fires in step 0 (a 40 nA pulse for one step lifts v by 20 mV), dst receives it
const char* two_neurons = R"(
dt_ms: 0.1
populations:
  - {name: src, size: 1, model: lif_cond, integrator: euler}
  - name: dst
    size: 1
    model: lif_cond
    receptors: [{name: ampa, tau_ms: 5, e_rev_mV: 0}]
projections:
  - {from: src, to: dst, receptor: ampa, rule: one_to_one, weight_nS: 5, delay_ms: 1}
stimuli:
  - {target: src, kind: step, amplitude_nA: 40, start_ms: 0, stop_ms: 0.1}
)";
}  // namespace

TEST(exp_synapse, delay_jump_and_decay) {
    brain_run b(two_neurons);
    b.steps(1);
    ASSERT_EQ(b.spikes.size(), 1u);
    EXPECT_EQ(b.spikes[0].step, 0u);
    // a spike of step 0 with a 10-step delay is added in step 10
    b.steps(9);
    EXPECT_EQ(b.var("dst", "v", 0), -60.0);
    const auto g = [&] { return b.state.populations[1].g[0]; };
    EXPECT_EQ(g(), 0.0);
    b.steps(1);
    EXPECT_DOUBLE_EQ(g(), 5.0);
    for (int k = 1; k <= 50; ++k) {
        b.steps(1);
        EXPECT_NEAR(g(), 5.0 * std::exp(-0.1 * k / 5.0), 1e-12);
    }
    EXPECT_GT(b.var("dst", "v", 0), -60.0);  // the excitatory conductance depolarised it
}

TEST(exp_synapse, projection_to_a_missing_receptor_names_the_line) {
    std::string yaml = two_neurons;
    yaml.replace(yaml.find("receptor: ampa"), 14, "receptor: nmda");
    try {
        brain_run b(yaml);
        FAIL();
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find(":10:36: population 'dst' has no receptor 'nmda'"), std::string::npos) << e.what();
    }
}

TEST(spike_generator, fires_at_the_given_times) {
    brain_run b(R"(
dt_ms: 0.1
populations:
  - name: gen
    size: 2
    model: spike_generator
    spike_times_ms: [[0.05, 1.0, 1.04, 7.3], [2.5]]
)");
    b.steps(100);
    ASSERT_EQ(b.spikes.size(), 4u);  // 1.0 and 1.04 share a step
    EXPECT_EQ(b.spikes[0].step, 0u);
    EXPECT_EQ(b.spikes[1].step, 10u);
    EXPECT_EQ(b.spikes[2].step, 25u);
    EXPECT_EQ(b.spikes[2].neuron, 1u);
    EXPECT_EQ(b.spikes[3].step, 73u);
    EXPECT_THROW(brain_run("dt_ms: 0.1\npopulations:\n  - {name: g, size: 3, model: spike_generator, spike_times_ms: [[1]]}\n"),
                 neuroloop::core::input_error);
}
