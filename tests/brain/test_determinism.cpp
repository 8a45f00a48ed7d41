// Box2D-style determinism: the same brain and seed give bit-identical spikes and state for 1, 2
// and 3 workers, and the step allocates nothing after construction.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {
// a small COBA-like network with a Poisson drive, a pulse train and mixed delays
const char* network = R"(
dt_ms: 0.1
populations:
  - name: drive
    size: 50
    model: poisson
    params: {rate_hz: 40}
  - name: exc
    size: 400
    model: lif_cond
    integrator: euler
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}, {name: i, tau_ms: 10, e_rev_mV: -80}]
    init: {v: {uniform: [-60, -50]}}
  - name: inh
    size: 100
    model: lif_cond
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}, {name: i, tau_ms: 10, e_rev_mV: -80}]
    init: {v: {normal: [-55, 3]}}
projections:
  - {from: drive, to: exc, receptor: e, rule: fixed_probability, p: 0.2, weight_nS: 3}
  - {from: exc, to: exc, receptor: e, rule: fixed_probability, p: 0.05, weight_nS: {normal: [2, 0.5]}, delay_ms: {uniform: [0.1, 3]}}
  - {from: exc, to: inh, receptor: e, rule: fixed_probability, p: 0.05, weight_nS: 3}
  - {from: inh, to: exc, receptor: i, rule: fixed_probability, p: 0.1, weight_nS: 20, delay_ms: 0.5}
stimuli:
  - {target: exc, kind: pulse_train, first: 0, count: 40, amplitude_nA: 3, width_ms: 1, period_ms: 20}
)";
}  // namespace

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

TEST(determinism, the_step_does_not_allocate) {
    auto m = brain_run::build(network, 1);
    neuroloop::core::thread_team team(2);
    neuroloop::brain::brain_state s(m, 2, 10);
    neuroloop::brain::advance(m, s, team, 10);  // warm-up
    allocations = 0;
    counting = true;
    for (int k = 0; k < 100; ++k) neuroloop::brain::advance(m, s, team, 10);
    counting = false;
    EXPECT_EQ(allocations.load(), 0);
    std::uint64_t events = 0;
    for (const auto& p : s.partitions) events += p.events;
    EXPECT_GT(events, 0u);
}
