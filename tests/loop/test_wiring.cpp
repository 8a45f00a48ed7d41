// A signal has exactly one writer: clashes between components, components of one kind sharing a
// name, commands no joint reads and keys written twice are located errors, never a signal that
// someone silently overwrites.
#include <gtest/gtest.h>

#include "../scenario/scenario_errors.hpp"

using neuroloop::test::error_of;
using neuroloop::test::read_file;
using neuroloop::test::scene_variant;
using neuroloop::test::source;
using neuroloop::test::temp_dir;

namespace {

std::string snake_scene(const std::string& rest) {
    return "world:\n  robots:\n    - name: snake\n      urdf: " + source("models/neurosnake/neurosnake.urdf") + "\n" + rest;
}

/// A stages transfer function 'plan' whose one stage holds `signal` at 0.1.
std::string one_stage_holding(const std::string& signal) {
    return "transfer_functions:\n  - name: plan\n    type: stages\n    rate_hz: 1000\n    stages:\n      - {stage: only, " + signal + ": '0.1'}\n";
}

std::string has(const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos ? "" : "'" + part + "' not in: " + message;
}

}  // namespace

TEST(wiring, an_object_named_like_a_robot_is_refused_rather_than_overwriting_its_pose) {
    temp_dir d;
    // on main the pole wrote world.dog.pos.z = 0 over the dog's 0.163 m
    const auto e = error_of(d, "world:\n  robots:\n    - {name: dog, urdf: " + source("models/aibo/aibo.urdf") +
                                   ", xyz_m: [0, 0, 0.175]}\n  objects:\n    - {name: dog, kind: pole, x_m: 2}\n");
    EXPECT_EQ(has(e, "scene.yaml:3:7: robot 'dog' writes 'world.dog.pos.x', which object 'dog' (at "), "");
    EXPECT_EQ(has(e, "scene.yaml:5:7)"), "");
}

TEST(wiring, a_transfer_function_writing_a_robot_signal_is_refused) {
    temp_dir d;
    const auto e = error_of(d, snake_scene("transfer_functions:\n"
                                           "  - {name: fake, type: expression, rate_hz: 1000, expression: '1', output: world.snake.pos.z}\n"));
    EXPECT_EQ(has(e, "scene.yaml:6:76: transfer function 'fake' writes 'world.snake.pos.z', which robot 'snake' (at "), "");
    EXPECT_EQ(has(e, "scene.yaml:3:7) writes already"), "");
}

TEST(wiring, a_command_no_joint_reads_is_refused_with_a_suggestion) {
    temp_dir d;
    const auto e = error_of(d, snake_scene("transfer_functions:\n"
                                           "  - {name: t, type: expression, rate_hz: 1000, expression: '1', output: cmd.snake.joint_14}\n"));
    EXPECT_EQ(has(e, "scene.yaml:6:73: transfer function 't': no robot or motor program reads 'cmd.snake.joint_14', did you mean"), "");
}

TEST(wiring, a_command_that_a_motor_program_drives_has_no_second_writer) {
    temp_dir d;
    const auto e = error_of(d, snake_scene("motor:\n  - {name: gait, kind: cpg, robot: snake}\n"
                                           "transfer_functions:\n"
                                           "  - {name: t, type: expression, rate_hz: 1000, expression: '1', output: cmd.snake.joint_3}\n"));
    EXPECT_EQ(has(e, "scene.yaml:8:73: transfer function 't' writes 'cmd.snake.joint_3', which motor program 'gait' (at "), "");
    EXPECT_EQ(has(e, "scene.yaml:6:5) writes already"), "");
}

TEST(wiring, a_stage_holding_a_command_no_joint_reads_is_refused) {
    temp_dir d;
    const auto e = error_of(d, snake_scene(one_stage_holding("cmd.snake.joint_14")));
    EXPECT_EQ(has(e, "scene.yaml:10:43: transfer function 'plan': no robot or motor program reads 'cmd.snake.joint_14'"), "");
}

TEST(wiring, a_stage_and_another_transfer_function_writing_one_signal_are_refused) {
    temp_dir d;
    const auto e = error_of(d, snake_scene(one_stage_holding("cmd.snake.joint_3") +
                                           "  - {name: other, type: expression, rate_hz: 1000, expression: '1', output: cmd.snake.joint_3}\n"));
    EXPECT_EQ(has(e, "transfer function 'other' writes 'cmd.snake.joint_3', which transfer function 'plan' (at "), "");
}

TEST(wiring, two_motor_programs_of_one_name_are_refused) {
    temp_dir d;
    const auto e = error_of(d, "world:\n  robots:\n    - {name: a, urdf: " + source("models/neurosnake/neurosnake.urdf") +
                                   "}\n    - {name: b, urdf: " + source("models/neurosnake/neurosnake.urdf") + ", xyz_m: [0, 2, 0]}\n" +
                                   "motor:\n  - {name: gait, kind: cpg, robot: a}\n  - {name: gait, kind: cpg, robot: b}\n");
    EXPECT_EQ(has(e, "scene.yaml:7:5: a second motor program 'gait' (the first at "), "");
    EXPECT_EQ(has(e, "scene.yaml:6:5)"), "");
}

TEST(wiring, two_transfer_functions_of_one_name_are_refused) {
    temp_dir d;
    const auto e = error_of(d, snake_scene("transfer_functions:\n"
                                           "  - {name: t, type: expression, rate_hz: 1000, expression: '1', output: x}\n"
                                           "  - {name: t, type: expression, rate_hz: 1000, expression: '2', output: y}\n"));
    EXPECT_EQ(has(e, "scene.yaml:7:5: a second transfer function 't' (the first at "), "");
    EXPECT_EQ(has(e, "scene.yaml:6:5)"), "");
}

TEST(wiring, two_sensors_of_one_name_are_refused) {
    temp_dir d;
    const std::string sensor = "  - {name: dvs, kind: dvs, camera: dvs, window_ms: 20}\n";
    const auto scene = scene_variant(d, "snake_headturn.yaml", {{sensor, sensor + "  - {name: dvs, kind: dvs, camera: dvs}\n"}});
    std::string e = "no error";
    try {
        const auto spec = neuroloop::scenario::read_scenario(scene);
        neuroloop::loop::trial t(spec, {});
    } catch (const neuroloop::core::input_error& x) {
        e = x.what();
    }
    EXPECT_EQ(has(e, "snake_headturn.yaml:29:5: a second sensor 'dvs' (the first at "), "");
    EXPECT_EQ(has(e, "snake_headturn.yaml:28:5)"), "");
}

TEST(wiring, a_key_given_twice_is_refused_not_silently_the_first) {
    temp_dir d;
    const auto e = error_of(d, "name: a\nduration_s: 1\nseed: 3\nduration_s: 2\n");
    EXPECT_EQ(has(e, "scene.yaml:4:1: key 'duration_s' given a second time (first at line 2)"), "");
    const auto nested = error_of(d, snake_scene("      xyz_m: [0, 0, 0.1]\n      xyz_m: [0, 0, 0.2]\n"));
    EXPECT_EQ(has(nested, "scene.yaml:6:7: world.robots[0]: key 'xyz_m' given a second time (first at line 5)"), "");
}

TEST(wiring, the_shipped_scenes_have_one_writer_per_signal) {
    for (const char* scene : {"dog_motions.yaml", "vnr_dog.yaml", "snake_pursuit.yaml", "snake_headturn.yaml", "snake_slither.yaml", "snake_pole.yaml"}) {
        const auto spec = neuroloop::scenario::read_scenario(source(std::string("scenes/") + scene));
        EXPECT_NO_THROW(neuroloop::loop::trial(spec, {})) << scene;
    }
}
