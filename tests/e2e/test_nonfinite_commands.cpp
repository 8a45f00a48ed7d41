// A joint command or CPG input that is not finite (an expression's 0/0 or sqrt(-1)) ends the run
// with exit 3, naming the signal and the time, with the run's outputs written: it never reaches
// ODE, which aborted on it with empty outputs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../test_util.hpp"

using namespace neuroloop::test;

namespace {

std::string snake_scene(const std::string& rest) {
    return "name: nonfinite\nduration_s: 0.05\nvideo: false\nworld:\n  robots:\n    - name: snake\n      urdf: " +
           source("models/neurosnake/neurosnake.urdf") + "\n" + rest;
}

}  // namespace

TEST(nonfinite_commands, a_nan_joint_command_exits_3_naming_the_command_and_time) {
    temp_dir d;
    const auto scene = d.file("s.yaml", snake_scene("transfer_functions:\n"
                                                    "  - {name: t, type: expression, rate_hz: 1000, expression: '0/0', output: cmd.snake.joint_3}\n"));
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    ASSERT_EQ(r.status, 3) << r.output;
    // written at the end of the first step, it would have entered the world in the second
    EXPECT_NE(r.output.find("numerical failure in cmd.snake.joint_3 at t = 1.000 ms"), std::string::npos) << r.output;
    const std::string events = read_file(d / "r/events.csv");
    EXPECT_NE(events.find(",loop,numerical_failure,numerical failure in cmd.snake.joint_3 at t = 1.000 ms"), std::string::npos) << events;
    EXPECT_NE(events.find(",loop,end,"), std::string::npos) << events;
    const auto summary = nlohmann::json::parse(read_file(d / "r/summary.json"));
    const std::string failure = summary["failure"];
    EXPECT_NE(failure.find("cmd.snake.joint_3"), std::string::npos) << failure;
    // the joint held still: its recorded angles are numbers, not NaN
    const auto traces = read_traces(d / "r", "world.snake.joint_3.angle");
    ASSERT_FALSE(traces.empty());
    for (const auto& [t, v] : traces.begin()->second) EXPECT_TRUE(std::isfinite(v)) << t;
}

TEST(nonfinite_commands, a_nan_cpg_input_exits_3_naming_the_input) {
    temp_dir d;
    const auto scene = d.file("s.yaml", snake_scene("motor:\n  - {name: gait, kind: cpg, robot: snake}\n"
                                                    "transfer_functions:\n"
                                                    "  - {name: steer, type: expression, rate_hz: 1000, expression: 'sqrt(-1)', output: motor.gait.bias_deg}\n"));
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    ASSERT_EQ(r.status, 3) << r.output;
    EXPECT_NE(r.output.find("numerical failure in motor.gait.bias_deg at t = 1.000 ms"), std::string::npos) << r.output;
    EXPECT_NE(read_file(d / "r/events.csv").find("numerical_failure,numerical failure in motor.gait.bias_deg"), std::string::npos);
}
