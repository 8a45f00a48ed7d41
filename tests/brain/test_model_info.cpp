// `neuroloop info MODEL`: the parameters a model is described with are the ones it reads.
#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/brain/model_info.hpp"
#include "neuroloop/brain/neuron_model.hpp"

using namespace neuroloop;

namespace {

const brain::parameter_info* find(const brain::neuron_model_info& m, const std::string& name) {
    for (const auto& p : m.parameters)
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace

TEST(model_info, lif_cond_lists_its_parameters_defaults_and_state) {
    const auto m = brain::describe_neuron_model("lif_cond");
    ASSERT_TRUE(m);
    const auto* c = find(*m, "C_pF");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->fallback, 200);
    EXPECT_GT(c->lo, 0);
    ASSERT_NE(find(*m, "t_ref_ms"), nullptr);
    EXPECT_EQ(find(*m, "E_L_mV")->fallback, -60);
    ASSERT_EQ(m->state.size(), 1u);
    EXPECT_EQ(m->state[0].first, "v");
    EXPECT_EQ(m->state[0].second, -60);
    EXPECT_EQ(m->default_integrator, "exponential_euler");
    EXPECT_EQ(m->integrators.size(), 2u);
    EXPECT_TRUE(m->needs.empty()) << m->needs;
}

// Every model builds with each described parameter set off its default: a name the list got wrong
// would be refused as unknown, a model whose reads the list missed would show nothing to set.
TEST(model_info, every_described_parameter_is_one_the_model_accepts) {
    for (const auto& name : brain::neuron_model_names()) {
        const auto m = brain::describe_neuron_model(name);
        ASSERT_TRUE(m) << name;
        if (!m->needs.empty()) continue;  // built from an ensemble or compartments as well
        brain::population_spec spec;
        spec.name = "p", spec.size = 1, spec.model = name;
        for (const auto& p : m->parameters) {
            const double v = p.fallback + 1 <= p.hi ? p.fallback + 1 : p.fallback;
            spec.params[p.name] = {v, {}};
        }
        const brain::receptor_table receptors;
        EXPECT_NO_THROW(brain::make_neuron_model({spec, 0.1, receptors, 0})) << name;
        spec.params["no_such_parameter"] = {1, {}};
        EXPECT_THROW(brain::make_neuron_model({spec, 0.1, receptors, 0}), core::input_error) << name;
    }
}

TEST(model_info, units_come_from_the_name) {
    EXPECT_EQ(brain::unit_of("tau_w_ms"), "ms");
    EXPECT_EQ(brain::unit_of("gNa_mS_cm2"), "mS_cm2");
    EXPECT_EQ(brain::unit_of("a"), "");
}

TEST(model_info, the_cli_prints_a_model_and_refuses_an_unknown_name) {
    auto r = test::run_neuroloop("info adex");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* s : {"tau_w_ms", "Delta_T_mV", "state variables", "  w "}) EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
    r = test::run_neuroloop("info lif_cnd");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("did you mean 'lif_cond'"), std::string::npos) << r.output;
    r = test::run_neuroloop("info dominance");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("a transfer function"), std::string::npos) << r.output;
}
