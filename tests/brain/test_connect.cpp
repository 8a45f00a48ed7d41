#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {
std::string network(const std::string& rule) {
    return R"(
dt_ms: 0.1
populations:
  - name: a
    size: 400
    model: lif_cond
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]
projections:
  - {from: a, to: a, receptor: e, )" + rule + R"(, weight_nS: {uniform: [1, 3]}, delay_ms: {uniform: [0.1, 2]}}
)";
}
}  // namespace

TEST(connect, fixed_probability_draws_binomial_counts) {
    const auto m = brain_run::build(network("rule: fixed_probability, p: 0.1"), 1);
    const double mean = 400.0 * 400 * 0.1, sd = std::sqrt(mean * 0.9);
    EXPECT_NEAR(static_cast<double>(m.synapses.size()), mean, 4 * sd);
    for (std::size_t k = 0; k < m.synapses.size(); ++k) {
        ASSERT_GE(m.synapses.weight[k], 1.0f);
        ASSERT_LT(m.synapses.weight[k], 3.0f);
    }
    for (const auto d : m.synapses.segment_delay) {
        ASSERT_GE(d, 1);
        ASSERT_LE(d, 20);
    }
    EXPECT_EQ(m.max_delay_steps, 20);
    // each row's segments have distinct delays and cover the row; targets ascend within a segment,
    // which the partitioned delivery relies on
    const auto& s = m.synapses;
    EXPECT_EQ(s.segment.back(), s.size());
    for (std::size_t i = 0; i < 400; ++i)
        for (auto seg = s.row[i]; seg < s.row[i + 1]; ++seg) {
            if (seg > s.row[i]) ASSERT_LT(s.segment_delay[seg - 1], s.segment_delay[seg]);
            for (auto k = s.segment[seg] + 1; k < s.segment[seg + 1]; ++k) ASSERT_LT(s.target[k - 1], s.target[k]);
        }
}

TEST(connect, all_to_all_without_self_and_one_to_one) {
    EXPECT_EQ(brain_run::build(network("rule: all_to_all, allow_self: false"), 1).synapses.size(), 400u * 399u);
    EXPECT_EQ(brain_run::build(network("rule: all_to_all"), 1).synapses.size(), 400u * 400u);
    EXPECT_EQ(brain_run::build(network("rule: one_to_one"), 1).synapses.size(), 400u);
}

TEST(connect, the_seed_decides_the_wiring) {
    const auto a = brain_run::build(network("rule: fixed_probability, p: 0.05"), 1);
    const auto b = brain_run::build(network("rule: fixed_probability, p: 0.05"), 1);
    const auto c = brain_run::build(network("rule: fixed_probability, p: 0.05"), 2);
    EXPECT_EQ(a.synapses.target, b.synapses.target);
    EXPECT_NE(a.synapses.target, c.synapses.target);
}
