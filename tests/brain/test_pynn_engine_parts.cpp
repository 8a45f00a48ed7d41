// The engine parts the PyNN backend stands on, against closed forms: sine and noise stimuli,
// Poisson sources with a dead time or a gamma order, explicit pairs with their own weights and
// delays read back, AdEx at Δ_T = 0, stochastic release, and a rebuilt brain that goes on from
// another's state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <tuple>
#include <vector>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// a passive membrane (no threshold within reach) driven by one stimulus: C dv/dt = −g_L (v − E_L) + I
std::string driven(const std::string& stimulus) {
    return R"(
dt_ms: 0.1
populations:
  - {name: cell, size: 2, model: lif_cond, params: {C_pF: 100, g_L_nS: 10, E_L_mV: 0, V_th_mV: 1e6}}
stimuli:
  - )" + stimulus + "\n";
}

TEST(EngineForPyNN, a_sine_stimulus_is_its_waveform_from_its_start) {
    brain_run b(driven("{name: ac, target: cell, kind: sine, amplitude_nA: 0.5, offset_nA: 0.1, frequency_hz: 50, phase_deg: 90, start_ms: 2}"));
    const auto& st = b.model.stimuli.at(0);
    for (std::uint64_t step = 20; step < 400; step += 7) {
        const double t_ms = (static_cast<double>(step) - 20) * 0.1;
        EXPECT_NEAR(st.current_pA(step), 100 + 500 * std::sin(2 * std::numbers::pi * 50 * t_ms / 1000 + std::numbers::pi / 2), 1e-9);
    }
    EXPECT_FALSE(st.active(19));
    b.steps(19);
    EXPECT_EQ(b.var("cell", "v", 0), 0.0);  // nothing before the start
}

TEST(EngineForPyNN, a_noise_stimulus_draws_once_per_interval_with_its_mean_and_spread) {
    brain_run b(driven("{name: noise, target: cell, kind: noise, mean_nA: 0.2, stdev_nA: 0.05, interval_ms: 1}"));
    const auto& st = b.model.stimuli.at(0);
    std::vector<double> draws;
    for (std::uint64_t step = 0; step < 200000; step += 10) {
        draws.push_back(st.current_pA(step));
        for (std::uint64_t k = 1; k < 10; ++k) ASSERT_EQ(st.current_pA(step + k), draws.back());  // held over the interval
    }
    const double mean = std::accumulate(draws.begin(), draws.end(), 0.0) / static_cast<double>(draws.size());
    double var = 0;
    for (double x : draws) var += (x - mean) * (x - mean);
    var /= static_cast<double>(draws.size() - 1);
    const double se = 50 / std::sqrt(static_cast<double>(draws.size()));
    EXPECT_NEAR(mean, 200, 5 * se);
    EXPECT_NEAR(std::sqrt(var), 50, 2.0);
}

std::vector<double> intervals_ms(const brain_run& b, std::size_t neurons) {
    std::vector<std::vector<double>> times(neurons);
    for (const auto& s : b.spikes) times[s.neuron].push_back(static_cast<double>(s.step) * 0.1);
    std::vector<double> out;
    for (const auto& t : times)
        for (std::size_t k = 1; k < t.size(); ++k) out.push_back(t[k] - t[k - 1]);
    return out;
}

TEST(EngineForPyNN, a_dead_time_keeps_the_mean_rate_and_no_interval_is_shorter) {
    brain_run b("dt_ms: 0.1\npopulations:\n  - {name: src, size: 200, model: poisson, params: {rate_hz: 50, dead_time_ms: 5}}\n");
    b.steps(20000);  // 2 s
    const auto isi = intervals_ms(b, 200);
    EXPECT_GE(*std::min_element(isi.begin(), isi.end()), 5.0 - 1e-9);
    const double rate = static_cast<double>(b.spikes.size()) / 200 / 2.0;
    EXPECT_NEAR(rate, 50, 4 * std::sqrt(50 / 400.0) + 1.5);  // the raised event rate restores r (to the step's discreteness)
}

TEST(EngineForPyNN, a_gamma_order_k_makes_intervals_of_gamma_shape_k) {
    brain_run b("dt_ms: 0.1\npopulations:\n  - {name: src, size: 200, model: poisson, params: {rate_hz: 120, gamma_order: 3}}\n");
    b.steps(20000);
    const auto isi = intervals_ms(b, 200);
    double mean = std::accumulate(isi.begin(), isi.end(), 0.0) / static_cast<double>(isi.size()), var = 0;
    for (double x : isi) var += (x - mean) * (x - mean);
    var /= static_cast<double>(isi.size() - 1);
    EXPECT_NEAR(mean, 3 / 0.120, 0.5);                 // k / rate
    EXPECT_NEAR(std::sqrt(var) / mean, 1 / std::sqrt(3.0), 0.03);  // CV of Gamma(k) is 1/√k
}

TEST(EngineForPyNN, explicit_pairs_keep_their_weights_and_delays_and_read_back) {
    brain_run b(R"(
dt_ms: 0.1
populations:
  - {name: a, size: 3, model: spike_generator, spike_times_ms: [[], [], []]}
  - {name: b, size: 2, model: lif_cond, receptors: [{name: exc, tau_ms: 5, e_rev_mV: 0}]}
projections:
  - {name: p, from: a, to: b, receptor: exc, rule: explicit, weight_nS: 0, delay_ms: 0.1, pairs: [[0, 1, 2.5, 1.2], [2, 0, 4, 3.4], [1, 1, 0.5, 0.1]]}
record: {connections: true}
)");
    const auto c = neuroloop::brain::connections_of(b.model, b.state, 0);
    ASSERT_EQ(c.pre.size(), 3u);
    std::vector<std::tuple<std::uint32_t, std::uint32_t, double, std::uint16_t>> got;
    for (std::size_t k = 0; k < 3; ++k) got.emplace_back(c.pre[k], c.post[k], c.weight[k], c.delay_steps[k]);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got[0], std::make_tuple(0u, 1u, 2.5, std::uint16_t{12}));
    EXPECT_EQ(got[1], std::make_tuple(1u, 1u, 0.5, std::uint16_t{1}));
    EXPECT_EQ(got[2], std::make_tuple(2u, 0u, 4.0, std::uint16_t{34}));
}

TEST(EngineForPyNN, adex_at_zero_slope_fires_at_its_threshold) {
    brain_run b(R"(
dt_ms: 0.01
populations:
  - {name: c, size: 1, model: adex, integrator: euler, params: {Delta_T_mV: 0, V_T_mV: -50.4, a_nS: 0, b_nA: 0}}
stimuli:
  - {name: i, target: c, kind: step, amplitude_nA: 1}
)");
    double last = -100;
    for (int k = 0; k < 3000 && b.spikes.empty(); ++k) {
        last = b.var("c", "v", 0);
        b.steps(1);
    }
    ASSERT_FALSE(b.spikes.empty());
    EXPECT_LT(last, -50.4);
    EXPECT_GT(last, -50.6);  // the step before the spike ended just below V_T
}

TEST(EngineForPyNN, a_rebuilt_brain_goes_on_from_the_state_it_adopts) {
    const std::string brain = R"(
dt_ms: 0.1
populations:
  - {name: drive, size: 40, model: poisson, params: {rate_hz: 80}}
  - {name: cell, size: 10, model: lif_cond, params: {t_ref_ms: 2}, receptors: [{name: exc, tau_ms: 5, e_rev_mV: 0}]}
projections:
  - {from: drive, to: cell, receptor: exc, rule: fixed_probability, p: 0.5, weight_nS: 3, delay_ms: 1.5}
)";
    brain_run whole(brain), first(brain), second(brain);
    whole.steps(3000);
    first.steps(1200);
    neuroloop::brain::adopt_dynamics(second.state, first.state);
    second.steps(1800);
    std::vector<neuroloop::brain::spike> joined(first.spikes);
    joined.insert(joined.end(), second.spikes.begin(), second.spikes.end());
    ASSERT_GT(whole.spikes.size(), 100u);
    ASSERT_EQ(joined.size(), whole.spikes.size());  // the same spikes, input in flight included
    for (std::size_t k = 0; k < joined.size(); ++k) {
        EXPECT_EQ(joined[k].step, whole.spikes[k].step);
        EXPECT_EQ(joined[k].neuron, whole.spikes[k].neuron);
    }
}

}  // namespace

namespace {

TEST(EngineForPyNN, a_stochastic_projection_crosses_with_its_release_probability) {
    // one spike every step onto 500 current synapses; the input the cells hold after each step,
    // against the same projection that always crosses, is the fraction that crossed
    const auto brain = [](double p) {
        return R"(
dt_ms: 0.1
populations:
  - {name: src, size: 1, model: poisson, params: {rate_hz: 10000}}
  - {name: cell, size: 500, model: lif_cond, params: {V_th_mV: 1e6}, receptors: [{name: i, tau_ms: 0.05}]}
projections:
  - {from: src, to: cell, receptor: i, rule: all_to_all, weight_pA: 1, delay_ms: 0.1, release_probability: )" +
               std::to_string(p) + "}\n";
    };
    brain_run stochastic(brain(0.3)), always(brain(1.0));
    double some = 0, all = 0;
    for (int step = 0; step < 400; ++step) {
        stochastic.steps(1);
        always.steps(1);
        for (std::size_t i = 0; i < 500; ++i) some += stochastic.state.populations[1].g[i], all += always.state.populations[1].g[i];
    }
    ASSERT_GT(all, 0.0);
    EXPECT_NEAR(some / all, 0.3, 0.01);  // σ ≈ 0.001 over 2·10⁵ draws
}

TEST(EngineForPyNN, a_plastic_projection_cannot_be_stochastic) {
    EXPECT_THROW(brain_run(R"(
dt_ms: 0.1
populations:
  - {name: a, size: 2, model: poisson}
  - {name: b, size: 2, model: lif_cond, receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]}
projections:
  - {from: a, to: b, receptor: e, rule: all_to_all, weight_nS: 1, release_probability: 0.5, stdp: {w_max_nS: 2}}
)"),
                 neuroloop::core::input_error);
}

}  // namespace
