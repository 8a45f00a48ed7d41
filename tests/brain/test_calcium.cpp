// Calcium: the library's calcium current fills a pool that relaxes with its τ, and the
// calcium-activated K channel it opens makes a squid axon's firing adapt; the same in a
// compartment of a compartmental neuron.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// a squid membrane with the library's cal and kahp; 20 µA/cm² from 20 to 220 ms
std::string squid(double g_kahp) {
    return fmt::format(R"(
dt_ms: 0.01
channel_files: [{}]
populations:
  - name: axon
    size: 1
    model: hh
    params: {{ca_tau_ms: 50}}
    channels: [{{name: cal, g_mS_cm2: 0.005}}, {{name: kahp, g_mS_cm2: {}}}]
stimuli:
  - {{target: axon, kind: step, amplitude_nA: 2, start_ms: 20, stop_ms: 220}}
)",
                       neuroloop::test::source("brains/channels.yaml"), g_kahp);
}

std::vector<double> spike_times_ms(const brain_run& r) {
    std::vector<double> t;
    for (const auto& s : r.spikes) t.push_back(static_cast<double>(s.step) * 0.01);
    return t;
}

}  // namespace

TEST(calcium, the_pool_fills_with_spikes_and_relaxes_with_its_time_constant) {
    brain_run r(squid(0));
    r.steps(22000);  // to 220 ms: the step ends
    const double peak = r.var("axon", "ca", 0);
    r.steps(10000);  // 100 ms more: the membrane is back at rest
    const double a = r.var("axon", "ca", 0);
    r.steps(5000);  // one τ later
    const double b = r.var("axon", "ca", 0);
    r.steps(100000);  // long after: the resting level
    const double rest = r.var("axon", "ca", 0);
    std::printf("calcium: %.3f uM after the spikes, %.4f uM at rest\n", peak, rest);
    EXPECT_GT(peak, 10 * rest);
    EXPECT_NEAR((b - rest) / (a - rest), std::exp(-1.0), 0.01 * std::exp(-1.0));
}

TEST(calcium, calcium_activated_potassium_makes_firing_adapt) {
    const auto isi_ratio = [](double g_kahp) {
        brain_run r(squid(g_kahp));
        r.steps(22000);
        const auto t = spike_times_ms(r);
        EXPECT_GE(t.size(), 6u) << "g_kahp " << g_kahp;
        return t.size() < 3 ? 0.0 : (t.back() - t[t.size() - 2]) / (t[1] - t[0]);
    };
    const double without = isi_ratio(0), with = isi_ratio(0.5);
    std::printf("last / first interspike interval: %.2f without K(Ca), %.2f with\n", without, with);
    EXPECT_NEAR(without, 1, 0.1);
    EXPECT_GT(with, 1.2);
}

TEST(calcium, a_compartment_has_its_own_pool) {
    const std::string yaml = fmt::format(R"(
dt_ms: 0.025
channel_files: [{}]
populations:
  - name: cell
    size: 1
    model: compartmental
    compartments:
      - {{name: soma, C_pF: 100, g_L_nS: 5, E_L_mV: -65, area_um2: 1000}}
      - {{name: dend, parent: soma, C_pF: 100, g_L_nS: 5, E_L_mV: -65, area_um2: 1000, ca_tau_ms: 30}}
    channels: [{{name: cal, g_mS_cm2: 0.5, compartment: dend}}]
stimuli:
  - {{target: cell, kind: step, amplitude_nA: 2, start_ms: 5, stop_ms: 6}}
)",
                                         neuroloop::test::source("brains/channels.yaml"));
    brain_run r(yaml);
    const auto& names = r.model.populations[0].model->state_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "ca_dend"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "ca"), names.end());  // the soma has no calcium channel
    const double before = r.var("cell", "ca_dend", 0);
    r.steps(400);  // the pulse depolarises the dendrite through the forward conductance
    EXPECT_GT(r.var("cell", "ca_dend", 0), before);
}

TEST(calcium, membrane_currents_are_probes_and_balance_at_rest) {
    const std::string yaml = fmt::format(R"(
dt_ms: 0.01
channel_files: [{}]
populations:
  - {{name: axon, size: 1, model: hh, channels: [{{name: km, g_mS_cm2: 0.5}}]}}
record:
  traces:
    - {{population: axon, neurons: [0], variable: i_Na}}
    - {{population: axon, neurons: [0], variable: i_K}}
    - {{population: axon, neurons: [0], variable: i_L}}
    - {{population: axon, neurons: [0], variable: i_km}}
)",
                                         neuroloop::test::source("brains/channels.yaml"));
    brain_run r(yaml);
    r.steps(50000);  // 500 ms without input: the membrane settles where its currents cancel
    double sum = 0, largest = 0;
    for (const auto& p : r.model.probes) {
        const double i = neuroloop::brain::read_probe(r.model, r.state, p);
        sum += i;
        largest = std::max(largest, std::abs(i));
    }
    ASSERT_EQ(r.model.probes.size(), 4u);
    EXPECT_GT(largest, 1.0);  // pA: the channels are open at rest, so the balance is not trivial
    EXPECT_LT(std::abs(sum), 1e-6 * largest + 1e-9);
    // i_km is ḡ w (E_K − v) from the state
    const double v = r.var("axon", "v", 0), w = r.var("axon", "km_w", 0);
    EXPECT_NEAR(neuroloop::brain::read_probe(r.model, r.state, r.model.probes[3]), 0.5 * 1e-4 * 1e6 * w * (-90 - v), 1e-9);
}
