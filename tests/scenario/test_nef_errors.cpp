// Bad NEF input in a brain file points at the place: an unknown ensemble, a function that does
// not parse, samples of the wrong width, a value of the wrong size, a max rate beyond 1/τ_ref.
#include <gtest/gtest.h>

#include "scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::temp_dir;

namespace {

std::string error_with(const std::string& brain_tail) {
    temp_dir d;
    d.file("brain.yaml", "dt_ms: 1\nensembles:\n  - {name: a, neurons: 20, dimensions: 2}\n  - {name: b, neurons: 20}\n" + brain_tail);
    return error_of(d, "brain: brain.yaml\nduration_s: 1\n");
}

}  // namespace

TEST(nef_errors, connection_from_an_unknown_ensemble) {
    const auto e = error_with("connections:\n  - {from: aa, to: b, function: 'x0'}\n");
    EXPECT_NE(e.find("brain.yaml:6:12: no ensemble named 'aa', did you mean 'a'?"), std::string::npos) << e;
}

TEST(nef_errors, function_that_does_not_parse) {
    const auto e = error_with("connections:\n  - {from: a, to: b, function: 'x0 * y'}\n");
    EXPECT_NE(e.find("brain.yaml:6:32: function output 0: Unexpected token \"y\" found at position 5. in 'x0 * y'"), std::string::npos) << e;
    EXPECT_NE(e.find("(expected an expression of x0 … x1 in muparser syntax)"), std::string::npos) << e;
}

TEST(nef_errors, decoded_width_must_match_the_target) {
    const auto e = error_with("connections:\n  - {from: b, to: a}\n");
    EXPECT_NE(e.find("brain.yaml:6:5: connection 'b->a' decodes 1 values into an ensemble of 2 dimensions"), std::string::npos) << e;
}

TEST(nef_errors, samples_of_the_wrong_width) {
    const auto e = error_with("connections:\n  - {from: a, to: b, samples: {x: [[0, 1], [1]], y: [0, 1]}}\n");
    EXPECT_NE(e.find("sample 1 has 1 values of x (expected 2 values each)"), std::string::npos) << e;
}

TEST(nef_errors, value_of_the_wrong_size) {
    const auto e = error_with("stimuli:\n  - {target: a, kind: value, value: [1]}\n");
    EXPECT_NE(e.find("brain.yaml:6:5: 1 values for an ensemble of 2 dimensions"), std::string::npos) << e;
}

TEST(nef_errors, max_rate_beyond_the_refractory_limit) {
    temp_dir d;
    d.file("brain.yaml", "dt_ms: 1\nensembles:\n  - {name: a, neurons: 20, max_rates_hz: [200, 600]}\n");
    const auto e = error_of(d, "brain: brain.yaml\nduration_s: 1\n");
    EXPECT_NE(e.find("brain.yaml:3:5: a max rate of 600 Hz is beyond 1/tau_ref = 500 Hz"), std::string::npos) << e;
}
