// Compartmental neurons: two passive compartments against the exact solution of their linear
// system (second order in dt), the direction of the forward and reverse conductances, a stiff
// coupling at dt 0.1 ms, a dendritic synapse firing the soma, and errors with their place.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

// soma (C 100 pF, g_L 5 nS) and dendrite (200 pF, 10 nS), E_L −65 mV, forward 20 nS, reverse
// 5 nS; 50 pA into the soma from t = 0; the threshold is out of reach
std::string passive(double dt_ms, const std::string& integrator = "crank_nicolson", double g_fwd = 20, double g_rev = 5) {
    return fmt::format(R"(
dt_ms: {}
populations:
  - name: cell
    size: 1
    model: compartmental
    integrator: {}
    params: {{V_th_mV: 100}}
    compartments:
      - {{name: soma, C_pF: 100, g_L_nS: 5, E_L_mV: -65}}
      - {{name: dend, parent: soma, C_pF: 200, g_L_nS: 10, E_L_mV: -65, g_forward_nS: {}, g_reverse_nS: {}}}
stimuli:
  - {{target: cell, kind: step, amplitude_nA: 0.05, start_ms: 0}}
)",
                       dt_ms, integrator, g_fwd, g_rev);
}

// the exact voltages at t: C dV/dt = A V + b
Eigen::Vector2d exact(double t_ms) {
    Eigen::Matrix2d a;
    a << -(5 + 5), 5, 20, -(10 + 20);  // soma row: leak, reverse from dend; dend row: forward from soma, leak
    a.row(0) /= 100, a.row(1) /= 200;
    const Eigen::Vector2d b((5 * -65.0 + 50) / 100, 10 * -65.0 / 200);
    const Eigen::Vector2d v_inf = -a.inverse() * b, v0(-65, -65);
    return v_inf + (a * t_ms).exp() * (v0 - v_inf);
}

double max_error(double dt_ms) {
    brain_run r(passive(dt_ms));
    double worst = 0;
    const auto steps = static_cast<std::uint64_t>(std::llround(1 / dt_ms));
    for (int ms = 1; ms <= 40; ++ms) {
        r.steps(steps);
        const Eigen::Vector2d want = exact(ms);
        worst = std::max({worst, std::abs(r.var("cell", "v", 0) - want[0]), std::abs(r.var("cell", "v_dend", 0) - want[1])});
    }
    return worst;
}

}  // namespace

TEST(compartments, two_passive_compartments_follow_the_exact_solution_at_second_order) {
    const double coarse = max_error(0.1), fine = max_error(0.05);
    std::printf("two compartments, max |V - exact|: %.2e mV at dt 0.1 ms, %.2e mV at 0.05 ms\n", coarse, fine);
    EXPECT_LT(coarse, 0.01);  // mV, over a 2.7 mV rise
    EXPECT_NEAR(coarse / fine, 4, 1) << coarse << " " << fine;
}

TEST(compartments, forward_couples_parent_to_child_and_reverse_child_to_parent) {
    // without the forward conductance the dendrite never hears the soma's current
    brain_run no_forward(passive(0.1, "crank_nicolson", 0, 5));
    no_forward.steps(2000);
    EXPECT_DOUBLE_EQ(no_forward.var("cell", "v_dend", 0), -65);
    EXPECT_NEAR(no_forward.var("cell", "v", 0), -65 + 50.0 / (5 + 5), 0.01);  // the reverse path still leaks into the dendrite's rest
    brain_run no_reverse(passive(0.1, "crank_nicolson", 20, 0));
    no_reverse.steps(2000);
    EXPECT_NEAR(no_reverse.var("cell", "v", 0), -65 + 50.0 / 5, 0.01);  // the soma alone
    EXPECT_NEAR(no_reverse.var("cell", "v_dend", 0), -65 + 20 * 10.0 / (10 + 20), 0.01);
}

TEST(compartments, a_stiff_coupling_stays_stable_at_a_tenth_of_a_millisecond) {
    // a coupling 10⁴ times C/dt: backward Euler settles both at the lumped steady state,
    // Crank–Nicolson stays bounded
    for (const char* integrator : {"backward_euler", "crank_nicolson"}) {
        brain_run r(passive(0.1, integrator, 1e6, 1e6));
        r.steps(2000);
        const double v = r.var("cell", "v", 0), vd = r.var("cell", "v_dend", 0);
        ASSERT_TRUE(std::isfinite(v) && std::isfinite(vd)) << integrator;
        EXPECT_LT(std::abs(v + 65), 10) << integrator;
        if (std::string(integrator) == "backward_euler") {
            EXPECT_NEAR(v, -65 + 50.0 / 15, 0.01);
            EXPECT_NEAR(vd, v, 0.01);
        }
    }
}

TEST(compartments, a_dendritic_synapse_fires_the_soma_only_through_the_reverse_conductance) {
    const auto brain = [](double g_rev) {
        return fmt::format(R"(
dt_ms: 0.1
populations:
  - {{name: src, size: 1, model: spike_generator, spike_times_ms: [[5, 6, 7, 8, 9, 10]]}}
  - name: cell
    size: 1
    model: compartmental
    params: {{V_th_mV: -50, V_reset_mV: -65, t_ref_ms: 2}}
    compartments:
      - {{name: soma, C_pF: 100, g_L_nS: 5, E_L_mV: -65}}
      - {{name: dend, parent: soma, C_pF: 100, g_L_nS: 5, E_L_mV: -65, g_forward_nS: 20, g_reverse_nS: {}}}
    receptors: [{{name: exc, tau_ms: 5, e_rev_mV: 0, compartment: dend}}]
projections:
  - {{from: src, to: cell, receptor: exc, rule: all_to_all, weight_nS: 15}}
)",
                           g_rev);
    };
    brain_run coupled(brain(20)), cut(brain(0));
    coupled.steps(300);
    cut.steps(300);
    const auto soma_spikes = [](const brain_run& r) {
        return std::count_if(r.spikes.begin(), r.spikes.end(), [&](const auto& s) { return s.neuron == 1; });
    };
    EXPECT_GE(soma_spikes(coupled), 1);
    EXPECT_EQ(soma_spikes(cut), 0);
    EXPECT_GT(cut.var("cell", "v_dend", 0), -60);  // the dendrite was depolarised all the same
}

TEST(compartments, bad_trees_are_refused_with_their_place) {
    const auto refused = [](const std::string& compartments, const std::string& extra, const std::string& message) {
        const std::string yaml = "dt_ms: 0.1\npopulations:\n  - name: cell\n    size: 1\n    model: compartmental\n    compartments:\n" + compartments + extra;
        try {
            brain_run r(yaml);
            ADD_FAILURE() << "accepted: " << message;
        } catch (const neuroloop::core::input_error& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("brain.yaml:"), std::string::npos) << e.what();
        }
    };
    const std::string tree = "      - {name: soma}\n      - {name: dend, parent: soma}\n";
    refused("      - {name: soma}\n      - {name: dend, parent: smoa}\n", "", "no earlier compartment 'smoa', did you mean 'soma'?");
    refused("      - {name: soma, parent: dend}\n", "", "the first compartment is the soma");
    refused("      - {name: soma, C_nF: 1}\n", "", "C_nF");
    refused(tree, "    receptors: [{name: exc, tau_ms: 5, e_rev_mV: 0, compartment: axon}]\n", "no compartment 'axon'");
}
