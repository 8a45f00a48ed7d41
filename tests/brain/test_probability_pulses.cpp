// Probability pulses (NCS's spike-probability input): each neuron starts a 1 ms, 3 nA pulse with
// probability p every millisecond; each pulse brings a resting LIF neuron to one spike.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {
std::string network(double p) {
    return R"(
dt_ms: 0.1
populations:
  - {name: col, size: 1000, model: lif_cond, params: {t_ref_ms: 2}}
stimuli:
  - {name: eye, target: col, kind: probability_pulses, amplitude_nA: 3, width_ms: 1, period_ms: 1, probability: )" +
           std::to_string(p) + "}\n";
}
}  // namespace

TEST(probability_pulses, one_pulse_one_spike_at_rate_p_per_ms) {
    brain_run b(network(0.02));
    b.steps(10000);  // 1 s
    // expected 0.02 × 1000 draws × 1000 neurons = 20000, less draws that fall while a neuron is
    // still pulsing or refractory (≈ 3 ms of every 50): about 19000 ± 140
    EXPECT_NEAR(static_cast<double>(b.spikes.size()), 20000 * (1 - 3 * 0.02), 5 * 140) << b.spikes.size();
}

TEST(probability_pulses, probability_set_at_run_time) {
    brain_run b(network(0));
    b.steps(1000);
    EXPECT_TRUE(b.spikes.empty());
    auto& p = b.state.stimulus_probability.at(0);
    std::fill(p.begin(), p.end(), 0.5);
    b.steps(1000);
    EXPECT_GT(b.spikes.size(), 10000u);  // ≈ 0.5 × 100 × 1000, fewer for refractoriness
}

TEST(probability_pulses, identical_for_any_partition) {
    brain_run one(network(0.05), 1), two(network(0.05), 2);
    one.steps(2000);
    two.steps(2000);
    ASSERT_EQ(one.spikes.size(), two.spikes.size());
    for (std::size_t k = 0; k < one.spikes.size(); ++k) ASSERT_EQ(one.spikes[k].neuron, two.spikes[k].neuron);
}
