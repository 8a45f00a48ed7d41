// A misspelt choice (a kind, a type, a rule, a direction) is located and gets "did you mean",
// wherever in a scene or brain file it is written.
#include <gtest/gtest.h>

#include "scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::source;
using neuroloop::test::temp_dir;

namespace {

std::string brain_with(const std::string& receptor_kind, const std::string& stdp_rule) {
    return "dt_ms: 0.1\npopulations:\n  - name: exc\n    size: 10\n    model: lif_cond\n"
           "    receptors: [{name: e, tau_ms: 5, e_rev_mV: 0, kind: " + receptor_kind + "}]\n"
           "projections:\n  - {from: exc, to: exc, receptor: e, rule: all_to_all, weight_nS: 1, stdp: {rule: " + stdp_rule + "}}\n";
}

std::string snake_with(const std::string& control, const std::string& motor_kind, const std::string& direction) {
    return "world:\n  robots:\n    - name: snake\n      urdf: " + source("models/neurosnake/neurosnake.urdf") +
           "\n      control: {type: " + control + "}\nmotor:\n  - {name: g, kind: " + motor_kind + ", robot: snake, direction: " + direction + "}\n";
}

void expect_suggestion(const std::string& error, const std::string& where, const std::string& suggestion) {
    EXPECT_NE(error.find(where), std::string::npos) << error;
    EXPECT_NE(error.find("did you mean '" + suggestion + "'"), std::string::npos) << error;
}

}  // namespace

TEST(enum_choices, in_a_brain_file) {
    temp_dir d;
    d.file("brain.yaml", brain_with("alpah", "additive"));
    expect_suggestion(error_of(d, "brain: brain.yaml\n"), "brain.yaml:6:57:", "alpha");
    d.file("brain.yaml", brain_with("alpha", "multiplicativ"));
    expect_suggestion(error_of(d, "brain: brain.yaml\n"), "brain.yaml:8:84:", "multiplicative");
}

TEST(enum_choices, in_a_scene) {
    temp_dir d;
    expect_suggestion(error_of(d, snake_with("velocty", "cpg", "head_first")), "scene.yaml:5:23:", "velocity");
    expect_suggestion(error_of(d, snake_with("position", "cgp", "head_first")), "scene.yaml:7:21:", "cpg");
    expect_suggestion(error_of(d, snake_with("position", "cpg", "tail_frist")), "scene.yaml:7:51:", "tail_first");
}
