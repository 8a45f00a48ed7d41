// A channel declared only in the brain file: the squid K channel written as an expression must
// behave as the compiled one; an M-current adapts firing; bad expressions point at their line.
#include <gtest/gtest.h>

#include "brain_fixture.hpp"

using neuroloop::test::brain_run;

namespace {

const char* declared_k = R"yaml(
channels:
  - name: kdecl
    e_rev_mV: -77
    gates:
      - {name: n, power: 4, alpha: "0.01*(v+55)/(1-exp(-(v+55)/10))", beta: "0.125*exp(-(v+65)/80)"}
  - name: km
    e_rev_mV: -77
    gates:
      - {name: w, inf: "1/(1+exp(-(v+35)/10))", tau_ms: "400/(3.3*exp((v+35)/20)+exp(-(v+35)/20))"}
)yaml";

std::string squid(const std::string& k_params, const std::string& channels) {
    return std::string("dt_ms: 0.01\n") + declared_k + R"(populations:
  - name: n
    size: 1
    model: hh
    params: {)" + k_params + "}\n" + channels + R"(stimuli:
  - {target: n, kind: step, amplitude_nA: 1, start_ms: 10, stop_ms: 60}
)";
}

}  // namespace

TEST(declared_channels, an_expression_k_channel_matches_the_compiled_one) {
    brain_run compiled(squid("gK_mS_cm2: 36", ""));
    brain_run declared(squid("gK_mS_cm2: 0", "    channels: [{name: kdecl, g_mS_cm2: 36}]\n"));
    double worst = 0;
    for (int k = 0; k < 100; ++k) {  // 100 ms
        compiled.steps(100);
        declared.steps(100);
        worst = std::max(worst, std::abs(compiled.var("n", "v", 0) - declared.var("n", "v", 0)));
    }
    ASSERT_EQ(compiled.spikes.size(), 4u);
    ASSERT_EQ(declared.spikes.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(compiled.spikes[k].step, declared.spikes[k].step);
    EXPECT_LT(worst, 0.01);  // mV: the table interpolation, 5 µV apart
    EXPECT_NEAR(declared.var("n", "kdecl_n", 0), compiled.var("n", "n", 0), 1e-4);
}

TEST(declared_channels, an_m_current_adapts_firing) {
    brain_run plain(squid("gK_mS_cm2: 36", ""));
    brain_run adapting(squid("gK_mS_cm2: 36", "    channels: [{name: km, g_mS_cm2: 2}]\n"));
    plain.steps(10000);
    adapting.steps(10000);
    EXPECT_LT(adapting.spikes.size(), plain.spikes.size());
    EXPECT_GT(adapting.var("n", "km_w", 0), 0.0);
}

TEST(declared_channels, errors_point_at_the_expression) {
    std::string bad = squid("gK_mS_cm2: 36", "");
    bad.replace(bad.find("0.125*exp"), 9, "0.125*exq");
    try {
        brain_run b(bad);
        FAIL();
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find(":7:77: kdecl.n beta:"), std::string::npos) << e.what();
    }
    try {
        brain_run b(squid("gK_mS_cm2: 36", "    channels: [{name: kdelc, g_mS_cm2: 1}]\n"));
        FAIL();
    } catch (const neuroloop::core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find("no channel named 'kdelc', did you mean 'kdecl'?"), std::string::npos) << e.what();
    }
}
