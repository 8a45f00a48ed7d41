// Box2D-style determinism: the same brain and seed give bit-identical spikes and state for 1, 2
// and 3 workers.
#include <gtest/gtest.h>

#include "brain_fixture.hpp"
#include "test_network.hpp"

using neuroloop::test::brain_run;
using neuroloop::test::network;

TEST(determinism, spikes_and_state_identical_for_1_2_and_3_workers) {
    brain_run one(network, 1);
    one.steps(3000);
    ASSERT_GT(one.spikes.size(), 1000u);  // a silent network would make the comparison vacuous
    for (std::size_t threads : {2u, 3u}) {
        brain_run many(network, threads);
        many.steps(3000);
        ASSERT_EQ(one.spikes.size(), many.spikes.size()) << threads << " workers";
        for (std::size_t k = 0; k < one.spikes.size(); ++k) {
            ASSERT_EQ(one.spikes[k].step, many.spikes[k].step) << "spike " << k;
            ASSERT_EQ(one.spikes[k].neuron, many.spikes[k].neuron) << "spike " << k;
        }
        for (std::size_t p = 0; p < one.state.populations.size(); ++p) {
            EXPECT_EQ(one.state.populations[p].vars, many.state.populations[p].vars);
            EXPECT_EQ(one.state.populations[p].g, many.state.populations[p].g);
        }
        EXPECT_EQ(one.state.weights, many.state.weights);
    }
}

TEST(determinism, a_different_seed_gives_different_spikes) {
    brain_run a(network, 1, 1), b(network, 1, 2);
    a.steps(500);
    b.steps(500);
    bool differ = a.spikes.size() != b.spikes.size();
    for (std::size_t k = 0; !differ && k < a.spikes.size(); ++k) differ = a.spikes[k].neuron != b.spikes[k].neuron;
    EXPECT_TRUE(differ);
}

TEST(determinism, vectorised_hodgkin_huxley_membranes_do_not_depend_on_the_workers) {
    // 150 Traub–Miles neurons: chunks of 64 lanes, the last one padded, and every worker's range
    // starts elsewhere within a chunk; the exp of each lane must not depend on where it falls
    const char* hh_network = R"(
dt_ms: 0.1
populations:
  - {name: drive, size: 40, model: poisson, params: {rate_hz: 200}}
  - name: cells
    size: 150
    model: traub_miles
    integrator: exponential_euler
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]
    init: {v: {uniform: [-70, -55]}}
projections:
  - {from: drive, to: cells, receptor: e, rule: fixed_probability, p: 0.2, weight_nS: 6}
)";
    brain_run one(hh_network, 1);
    one.steps(2000);
    ASSERT_GT(one.spikes.size(), 100u);
    for (std::size_t threads : {2u, 3u}) {
        brain_run many(hh_network, threads);
        many.steps(2000);
        ASSERT_EQ(one.spikes.size(), many.spikes.size()) << threads << " workers";
        for (std::size_t p = 0; p < one.state.populations.size(); ++p) EXPECT_EQ(one.state.populations[p].vars, many.state.populations[p].vars);
    }
}
