#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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
        ASSERT_LE(m.synapses.weight[k], 3.0f);  // [1, 3) in double; a float may round up to 3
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

TEST(connect, fixed_indegree_gives_every_target_k_distinct_partners) {
    const auto m = brain_run::build(network("rule: fixed_indegree, indegree: 25, allow_self: false"), 3);
    ASSERT_EQ(m.synapses.size(), 400u * 25u);
    std::vector<int> in(400, 0);
    std::vector<std::vector<bool>> seen(400, std::vector<bool>(400, false));
    for (std::size_t pre = 0; pre < 400; ++pre)
        for (auto seg = m.synapses.row[pre]; seg < m.synapses.row[pre + 1]; ++seg)
            for (auto k = m.synapses.segment[seg]; k < m.synapses.segment[seg + 1]; ++k) {
                const std::size_t post = m.synapses.target[k];  // one receptor: input index = neuron
                ASSERT_NE(pre, post);
                ASSERT_FALSE(seen[post][pre]) << "duplicate " << pre << "→" << post;
                seen[post][pre] = true;
                ++in[post];
            }
    for (int d : in) ASSERT_EQ(d, 25);
}

TEST(connect, explicit_pairs_and_their_range_check) {
    const auto m = brain_run::build(network("rule: explicit, pairs: [[0, 1], [5, 399], [5, 2]]"), 1);
    EXPECT_EQ(m.synapses.size(), 3u);
    try {
        brain_run::build(network("rule: explicit, pairs: [[0, 400]]"), 1);
        FAIL();
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("pair [0, 400] outside"), std::string::npos) << e.what();
    }
}

TEST(connect, distance_dependent_on_a_grid_follows_the_gaussian_profile) {
    // a 20 × 20 sheet at 10 µm spacing; p(d) = 0.8 e^{−d²/2σ²}, σ = 30 µm
    const std::string yaml = R"(
dt_ms: 0.1
populations:
  - name: a
    size: 400
    model: lif_cond
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]
    placement: {kind: grid, shape: [20, 20, 1], spacing_um: [10, 10, 10]}
projections:
  - {from: a, to: a, receptor: e, rule: distance_dependent, p: 0.8, sigma_um: 30, weight_nS: 1, allow_self: false}
)";
    const auto m = brain_run::build(yaml, 5);
    const auto& pos = m.populations[0].position;
    EXPECT_EQ(pos[21][0], 10.0);  // neuron 21: x = 1, y = 1
    EXPECT_EQ(pos[21][1], 10.0);
    // connected fraction at d = 10 µm (nearest neighbours) and at d ≥ 100 µm
    std::size_t near_pairs = 0, near_links = 0, far_pairs = 0, far_links = 0;
    std::vector<std::vector<bool>> linked(400, std::vector<bool>(400, false));
    for (std::size_t pre = 0; pre < 400; ++pre)
        for (auto seg = m.synapses.row[pre]; seg < m.synapses.row[pre + 1]; ++seg)
            for (auto k = m.synapses.segment[seg]; k < m.synapses.segment[seg + 1]; ++k) linked[pre][m.synapses.target[k]] = true;
    for (std::size_t i = 0; i < 400; ++i)
        for (std::size_t j = 0; j < 400; ++j) {
            const double d = std::hypot(pos[i][0] - pos[j][0], pos[i][1] - pos[j][1]);
            if (std::abs(d - 10) < 1e-9) near_pairs++, near_links += linked[i][j];
            if (d >= 100) far_pairs++, far_links += linked[i][j];
        }
    const double expected = 0.8 * std::exp(-100.0 / (2 * 900)), n = static_cast<double>(near_pairs);
    EXPECT_NEAR(near_links / n, expected, 4 * std::sqrt(expected * (1 - expected) / n));
    EXPECT_LT(static_cast<double>(far_links) / static_cast<double>(far_pairs), 0.0031);  // p(d ≥ 100 µm) <= 0.8 e^{−5.6}
}

TEST(placement, column_and_box_stay_inside_and_a_grid_must_fit) {
    const auto m = brain_run::build(R"(
dt_ms: 0.1
populations:
  - {name: c, size: 500, model: lif_cond, placement: {kind: column, radius_um: 40, height_um: 300, origin_um: [100, 0, 0]}}
  - {name: b, size: 500, model: lif_cond, placement: {kind: box, size_um: [10, 20, 30]}}
)", 2);
    for (const auto& x : m.populations[0].position) {
        ASSERT_LE(std::hypot(x[0] - 100, x[1]), 40.0);
        ASSERT_GE(x[2], 0.0);
        ASSERT_LE(x[2], 300.0);
    }
    for (const auto& x : m.populations[1].position) {
        ASSERT_LE(x[0], 10.0);
        ASSERT_LE(x[1], 20.0);
        ASSERT_LE(x[2], 30.0);
    }
    EXPECT_THROW(brain_run::build("dt_ms: 0.1\npopulations:\n  - {name: g, size: 10, model: lif_cond, placement: {kind: grid, shape: [3, 3, 1]}}\n", 1),
                 neuroloop::core::input_error);
}
