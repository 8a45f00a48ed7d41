// Probes of projections read the weights, eligibility and short-term state the brain uses, and
// a bad probe is refused with its place in the brain file.
#include <gtest/gtest.h>

#include <cmath>

#include "brain_fixture.hpp"

using neuroloop::brain::read_probe;
using neuroloop::test::brain_run;

namespace {

const neuroloop::brain::synapse_probe& probe(const brain_run& b, const std::string& name) {
    for (const auto& p : b.model.synapse_probes)
        if (p.name == name) return p;
    throw std::runtime_error("no probe " + name);
}

neuroloop::brain::trace_spec projection_trace(const std::string& variable, std::vector<std::size_t> neurons = {},
                                              std::vector<std::pair<std::size_t, std::size_t>> pairs = {}) {
    neuroloop::brain::trace_spec t;
    t.projection = "src->dst";
    t.variable = variable;
    t.neurons = std::move(neurons);
    t.pairs = std::move(pairs);
    return t;
}

}  // namespace

TEST(synapse_probes, weight_and_eligibility_follow_reward_modulated_stdp) {
    auto spec = neuroloop::test::reference_brain("stdp_pair");
    auto& stdp = *spec.projections[0].stdp;
    stdp.reward_modulated = true, stdp.tau_elig_ms = 200, stdp.learning_rate = 0.5;
    spec.record.traces = {projection_trace("weight"), projection_trace("eligibility", {}, {{0, 0}})};
    brain_run b(spec);
    b.steps(1150);  // pre at 10 ms, post at 15 ms; now t = 115 ms
    const double e = 0.1 * 10 * std::exp(-5.0 / 20) * std::exp(-100.0 / 200);  // as in test_stdp
    EXPECT_NEAR(read_probe(b.model, b.state, probe(b, "brain.src->dst[0:0].eligibility")), e, 1e-9);
    EXPECT_DOUBLE_EQ(read_probe(b.model, b.state, probe(b, "brain.src->dst.weight")), 2.0);
    neuroloop::brain::apply_reward(b.model, b.state, 2.0);
    EXPECT_NEAR(read_probe(b.model, b.state, probe(b, "brain.src->dst.weight")), 2 + 0.5 * 2.0 * e, 1e-5);
}

TEST(synapse_probes, short_term_state_is_what_the_last_spike_used) {
    auto spec = neuroloop::test::reference_brain("stp_depressing");  // U 0.5, τ_rec 800 ms, a spike every 50 ms
    spec.record.traces = {projection_trace("stp_R", {0}), projection_trace("stp_u", {0}), projection_trace("efficacy", {0})};
    brain_run b(spec);
    EXPECT_DOUBLE_EQ(read_probe(b.model, b.state, probe(b, "brain.src->dst[0].stp_u")), 0.5);  // before any spike: U
    b.steps(501);  // two spikes, at 0 and 50 ms
    const double r2 = 1 + (1 - 0.5 - 1) * std::exp(-50.0 / 800);
    EXPECT_NEAR(read_probe(b.model, b.state, probe(b, "brain.src->dst[0].stp_R")), r2, 1e-12);
    EXPECT_NEAR(read_probe(b.model, b.state, probe(b, "brain.src->dst[0].efficacy")), 0.5 * r2, 1e-12);
}

TEST(synapse_probes, bad_probes_are_refused) {
    const auto refused = [](neuroloop::brain::brain_spec spec, neuroloop::brain::trace_spec t, const std::string& message) {
        t.loc = {"brain.yaml", 7, 5};
        spec.record.traces = {t};
        try {
            neuroloop::brain::build_brain(spec, 1);
            ADD_FAILURE() << "accepted: " << message;
        } catch (const neuroloop::core::input_error& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("brain.yaml:7:5"), std::string::npos) << e.what();
        }
    };
    const auto stdp = neuroloop::test::reference_brain("stdp_pair"), stp = neuroloop::test::reference_brain("stp_depressing");
    auto misspelt = projection_trace("weight");
    misspelt.projection = "src->dts";
    refused(stdp, misspelt, "no projection named 'src->dts', did you mean 'src->dst'?");
    refused(stdp, projection_trace("eligibility"), "projection 'src->dst' has no eligibility");
    refused(stdp, projection_trace("stp_R", {0}), "has no short-term plasticity");
    refused(stp, projection_trace("stp_R"), "a quantity of presynaptic neurons");
    refused(stp, projection_trace("stp_R", {1}), "neuron 1 outside population 'src'");
    refused(stdp, projection_trace("weight", {}, {{0, 1}}), "no synapse 0 → 1");
    refused(stdp, projection_trace("wieght"), "no variable 'wieght', did you mean 'weight'?");
}
