// Bad world and motor sections name file:line:col, what is wrong and what was expected.
#include <gtest/gtest.h>

#include "scenario_errors.hpp"

using neuroloop::test::source;
using neuroloop::test::error_of;
using neuroloop::test::temp_dir;

namespace {

std::string snake(const std::string& robot_extra, const std::string& motor = "") {
    return "world:\n  robots:\n    - name: snake\n      urdf: " + source("models/neurosnake/neurosnake.urdf") + "\n" + robot_extra + motor;
}
}  // namespace

TEST(world_errors, a_misspelt_joint_in_joint_control) {
    temp_dir d;
    const auto e = error_of(d, snake("      joint_control: {joint_14: {kp: 5}, joint_1x: {kp: 5}}\n"));
    EXPECT_NE(e.find("scene.yaml:5:22:"), std::string::npos) << e;
    EXPECT_NE(e.find("no movable joint 'joint_14'"), std::string::npos) << e;
}

TEST(world_errors, a_missing_urdf) {
    temp_dir d;
    const auto e = error_of(d, "world:\n  robots:\n    - {name: r, urdf: nowhere.urdf}\n");
    EXPECT_NE(e.find("scene.yaml:3:23:"), std::string::npos) << e;
    EXPECT_NE(e.find("URDF file '" + d / "nowhere.urdf' not found"), std::string::npos) << e;
}

TEST(world_errors, an_unknown_gait_with_a_suggestion) {
    temp_dir d;
    const auto e = error_of(d, snake("", "motor:\n  - {name: g, kind: cpg, robot: snake, gait: sliterhing}\n"));
    EXPECT_NE(e.find("scene.yaml:6:46:"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'slithering'"), std::string::npos) << e;
}

TEST(world_errors, a_motor_program_for_a_robot_that_is_not_there) {
    temp_dir d;
    const auto e = error_of(d, snake("", "motor:\n  - {name: g, kind: cpg, robot: snek}\n"));
    EXPECT_NE(e.find("scene.yaml:6:33:"), std::string::npos) << e;
    EXPECT_NE(e.find("no robot 'snek'"), std::string::npos) << e;
}

TEST(world_errors, a_physics_step_that_does_not_divide_the_loop_step) {
    temp_dir d;
    const auto e = error_of(d, "world:\n  physics: {step_ms: 0.3}\n");
    EXPECT_NE(e.find("scene.yaml:2:22:"), std::string::npos) << e;
    EXPECT_NE(e.find("does not divide the loop step"), std::string::npos) << e;
}
