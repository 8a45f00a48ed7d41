// Bad input names file:line:col, says what is wrong and what was expected.
#include <gtest/gtest.h>

#include <regex>

#include "scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::temp_dir;

namespace {
const char* brain = R"(dt_ms: 0.1
populations:
  - name: exc
    size: 10
    model: lif_cond
    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0}]
projections:
  - {from: exc, to: exc, receptor: e, rule: all_to_all, weight_nS: 1}
)";

}  // namespace

TEST(scenario_errors, misspelt_key_with_suggestion) {
    temp_dir d;
    d.file("brain.yaml", brain);
    const auto e = error_of(d, "brain: brain.yaml\nduraton_s: 2\n");
    EXPECT_NE(e.find("scene.yaml:2:1: unknown key 'duraton_s', did you mean 'duration_s'?"), std::string::npos) << e;
    EXPECT_NE(e.find("(expected one of"), std::string::npos) << e;
}

TEST(scenario_errors, string_where_a_number_belongs) {
    temp_dir d;
    d.file("brain.yaml", brain);
    const auto e = error_of(d, "brain: brain.yaml\nduration_s: long\n");
    EXPECT_NE(e.find("scene.yaml:2:13: duration_s: got 'long' (expected a number in"), std::string::npos) << e;
}

TEST(scenario_errors, missing_brain_file) {
    temp_dir d;
    const auto e = error_of(d, "duration_s: 1\nbrain: nowhere.yaml\n");
    EXPECT_NE(e.find("scene.yaml:2:8: brain: brain file"), std::string::npos) << e;
    EXPECT_NE(e.find("nowhere.yaml' not found"), std::string::npos) << e;
}

TEST(scenario_errors, projection_to_a_population_that_does_not_exist) {
    temp_dir d;
    std::string b = brain;
    b.replace(b.find("to: exc"), 7, "to: exd");
    d.file("brain.yaml", b);
    const auto e = error_of(d, "brain: brain.yaml\n");
    EXPECT_NE(e.find("brain.yaml:8:21: no population named 'exd', did you mean 'exc'?"), std::string::npos) << e;
}

TEST(scenario_errors, out_of_range_and_wrong_shape) {
    temp_dir d;
    std::string b = brain;
    b.replace(b.find("size: 10"), 8, "size: -3");
    d.file("brain.yaml", b);
    auto e = error_of(d, "brain: brain.yaml\n");
    EXPECT_NE(e.find("brain.yaml:4:11: populations[0].size: out of range (got -3)"), std::string::npos) << e;
    d.file("brain.yaml", brain);
    e = error_of(d, "brain: brain.yaml\ntransfer_functions: {name: x}\n");
    EXPECT_NE(e.find("scene.yaml:2:21: transfer_functions: got a map (expected a list)"), std::string::npos) << e;
}

TEST(scenario_errors, transfer_function_with_unknown_type_or_population) {
    temp_dir d;
    d.file("brain.yaml", brain);
    auto e = error_of(d, "brain: brain.yaml\ntransfer_functions:\n  - {name: r, type: population_rat, rate_hz: 100, population: exc}\n");
    EXPECT_NE(e.find("scene.yaml:3:21: unknown transfer function type 'population_rat', did you mean 'population_rate'?"), std::string::npos) << e;
    e = error_of(d, "brain: brain.yaml\ntransfer_functions:\n  - {name: r, type: population_rate, rate_hz: 100, population: ex}\n");
    EXPECT_NE(e.find("scene.yaml:3:64: r: no population named 'ex', did you mean 'exc'?"), std::string::npos) << e;
}

TEST(scenario_errors, invalid_yaml_has_a_position) {
    temp_dir d;
    const auto e = error_of(d, "brain: [unclosed\n");
    EXPECT_TRUE(std::regex_search(e, std::regex(R"(scene\.yaml:\d+:\d+: invalid YAML)"))) << e;
}
