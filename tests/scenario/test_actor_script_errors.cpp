// An actor's script with conditions: times that cannot be known, keys that do not belong and
// conditions over signals that do not exist name file:line:col and what was expected.
#include <gtest/gtest.h>

#include "scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::temp_dir;

namespace {

std::string actor(const std::string& entries) {
    return "world:\n  objects:\n    - name: actor\n      kind: actor\n      script:\n        - {at_s: 1, do: raise_bat}\n" + entries;
}

}  // namespace

TEST(actor_script_errors, a_condition_over_the_actors_own_signals_is_fine) {
    temp_dir d;
    EXPECT_EQ(error_of(d, actor("        - {when: \"world.actor.bat > 0.9\", do: step_back, timeout_s: 2}\n        - {after_s: 1, do: lower_bat}\n")),
              "no error");
}

TEST(actor_script_errors, at_s_after_an_entry_that_waits) {
    temp_dir d;
    const auto e = error_of(d, actor("        - {when: \"world.actor.bat > 0.9\", do: step_back}\n        - {at_s: 3, do: lower_bat}\n"));
    EXPECT_NE(e.find("scene.yaml:8:18:"), std::string::npos) << e;
    EXPECT_NE(e.find("at_s after an entry that waits"), std::string::npos) << e;
    EXPECT_NE(e.find("(expected after_s"), std::string::npos) << e;
}

TEST(actor_script_errors, both_times_no_time_and_a_timeout_without_a_condition) {
    temp_dir d;
    for (const auto& [entry, says] : {std::pair{"        - {at_s: 2, after_s: 1, do: lower_bat}\n", "both at_s and after_s"},
                                      std::pair{"        - {do: lower_bat}\n", "an entry without a time"},
                                      std::pair{"        - {after_s: 1, do: lower_bat, timeout_s: 2}\n", "timeout_s of an entry that does not wait"}}) {
        const auto e = error_of(d, actor(entry));
        EXPECT_NE(e.find("scene.yaml:7:"), std::string::npos) << e;
        EXPECT_NE(e.find(says), std::string::npos) << e;
        EXPECT_NE(e.find("(expected "), std::string::npos) << e;
    }
}

TEST(actor_script_errors, a_misspelt_signal_in_a_condition_with_a_suggestion) {
    temp_dir d;
    const auto e = error_of(d, actor("        - {when: \"world.actor.bta > 0.9\", do: step_back}\n"));
    EXPECT_NE(e.find("scene.yaml:7:18:"), std::string::npos) << e;
    EXPECT_NE(e.find("actor.script: no signal named 'world.actor.bta', did you mean 'world.actor.bat'"), std::string::npos) << e;
}
