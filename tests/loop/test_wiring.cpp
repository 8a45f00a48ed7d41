// A signal has exactly one writer: clashes between components, components of one kind sharing a
// name, commands no joint reads and keys written twice are located errors, never a signal that
// someone silently overwrites. Readers declare themselves, so `check --wiring` prints who writes
// and reads each channel, and an output the scene names that nothing reads is a warning.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>

#include "../scenario/scenario_errors.hpp"
#include "neuroloop/core/wiring.hpp"

using neuroloop::test::error_of;
using neuroloop::test::read_file;
using neuroloop::test::run_neuroloop;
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

/// "line:col" (1-based) of the first `needle` in `text`, found after `after`: where the scene
/// reader locates the value written there.
std::string at(const std::string& text, const std::string& needle, const std::string& after = "") {
    const auto from = text.find(after);
    const auto p = text.find(needle, from == std::string::npos ? 0 : from);
    if (p == std::string::npos) return "'" + needle + "' not in the scene";
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(p), '\n');
    const auto line_start = text.rfind('\n', p);
    return fmt::format("{}:{}", line, p - (line_start == std::string::npos ? 0 : line_start + 1) + 1);
}

/// What `neuroloop <args>` prints on stderr alone, and its exit status.
neuroloop::test::command_result stderr_of(const std::string& args) {
    return neuroloop::test::run_command("{ " + std::string(NEUROLOOP_BINARY) + " " + args + " >/dev/null; }");
}

/// The cells of the table row for `channel` (columns are two or more spaces apart).
std::vector<std::string> row_of(const std::string& table, const std::string& channel) {
    std::istringstream in(table);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(channel + " ", 0) != 0) continue;
        std::vector<std::string> cells;
        const std::regex gap("  +");
        for (std::sregex_token_iterator it(line.begin(), line.end(), gap, -1), end; it != end; ++it) cells.push_back(*it);
        return cells;
    }
    return {};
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

TEST(wiring, check_refuses_a_second_writer_at_its_output) {
    temp_dir d;
    const std::string scene = snake_scene("transfer_functions:\n"
                                          "  - {name: a, type: expression, rate_hz: 100, expression: world.snake.pos.x, output: shared.x}\n"
                                          "  - {name: b, type: expression, rate_hz: 100, expression: world.snake.pos.y, output: shared.x}\n");
    const auto path = d.file("scene.yaml", scene);
    const auto r = run_neuroloop("check " + path);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(has(r.output, fmt::format("{}:{}: transfer function 'b' writes 'shared.x', which transfer function 'a' (at {}:{}) writes already", path,
                                        at(scene, "shared.x", "name: b"), path, at(scene, "{name: a"))),
              "");
}

TEST(wiring, check_refuses_a_command_no_joint_reads_at_its_output) {
    temp_dir d;
    const std::string scene = snake_scene("transfer_functions:\n"
                                          "  - {name: steer, type: expression, rate_hz: 100, expression: '0.1', output: cmd.snake.joint_99}\n");
    const auto path = d.file("scene.yaml", scene);
    const auto r = run_neuroloop("check " + path);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(has(r.output, fmt::format("{}:{}: transfer function 'steer': no robot or motor program reads 'cmd.snake.joint_99'", path,
                                        at(scene, "cmd.snake.joint_99"))),
              "");
}

TEST(wiring, check_wiring_lists_each_channel_with_its_writer_readers_and_rate) {
    const auto r = run_neuroloop("check --wiring " + source("scenes/snake_headturn.yaml"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(row_of(r.output, "channel"), (std::vector<std::string>{"channel", "writer", "readers", "rate"}));
    // the DVS renders at its camera's 1000 Hz; retina_left feeds alpha_left to the brain
    EXPECT_EQ(row_of(r.output, "sense.dvs.alpha_left"),
              (std::vector<std::string>{"sense.dvs.alpha_left", "sensor 'dvs'", "transfer function 'retina_left'", "1000 Hz"}));
    EXPECT_EQ(row_of(r.output, "cmd.snake.joint_1"), (std::vector<std::string>{"cmd.snake.joint_1", "transfer function 'head'", "robot 'snake'", "1000 Hz"}));
    // encoders at the robot's sensor_rate_hz: 100; a joint no one drives keeps its initial angle
    EXPECT_EQ(row_of(r.output, "world.snake.joint_1.angle"), (std::vector<std::string>{"world.snake.joint_1.angle", "robot 'snake'", "—", "100 Hz"}));
    EXPECT_EQ(row_of(r.output, "cmd.snake.joint_2"), (std::vector<std::string>{"cmd.snake.joint_2", "—", "robot 'snake'", "—"}));
}

TEST(wiring, an_output_nothing_reads_is_a_located_warning_and_not_a_failure) {
    temp_dir d;
    const std::string scene = "name: unread\nduration_s: 0.01\nvideo: false\n" +
                              snake_scene("transfer_functions:\n"
                                          "  - {name: lead, type: expression, rate_hz: 100, expression: world.snake.pos.x, output: probe.x}\n"
                                          "  - {name: twice, type: expression, rate_hz: 100, expression: 2 * probe.x, output: probe.twice}\n");
    const auto path = d.file("scene.yaml", scene);
    // probe.x is read by 'twice'; the robot's dozens of sensor channels nobody reads are no warning
    const std::string warning = fmt::format("{}:{}: warning: transfer function 'twice' writes 'probe.twice', which nothing reads\n", path, at(scene, "probe.twice"));
    const auto checked = stderr_of("check " + path);
    EXPECT_EQ(checked.status, 0);
    EXPECT_EQ(checked.output, warning);
    const auto ran = stderr_of("run " + path + " --no-video --out " + d / "run");
    EXPECT_EQ(ran.status, 0);
    EXPECT_EQ(ran.output, warning);
}

TEST(wiring, a_sensor_none_of_whose_outputs_is_read_is_one_warning_at_the_sensor) {
    // snake_pass_explore keeps its DVS for the video inset only; snake_headturn reads two of six
    const auto explore = stderr_of("check " + source("scenes/snake_pass_explore.yaml"));
    EXPECT_EQ(explore.status, 0);
    const std::string scene = read_file(source("scenes/snake_pass_explore.yaml"));
    EXPECT_EQ(explore.output, fmt::format("{}:{}: warning: sensor 'dvs' writes 6 signals ('sense.dvs.events', …), none of which anything reads\n",
                                          source("scenes/snake_pass_explore.yaml"), at(scene, "{name: dvs, kind: dvs")));
    EXPECT_EQ(stderr_of("check " + source("scenes/snake_headturn.yaml")).output, "");
}

TEST(wiring, the_table_aligns_columns_and_names_each_reader_once) {
    neuroloop::core::signal_bus bus;
    const auto eye = bus.declare_component("sensor 'eye'", {"s.yaml", 4, 5}, 10);
    const auto tf = bus.declare_component("transfer function 'ü'", {"s.yaml", 9, 5});
    bus.declare_output("sense.eye.found", eye);
    bus.declare_input("sense.eye.found", tf, 0, {"s.yaml", 9, 40});
    bus.declare_input("sense.eye.found", tf, 0, {"s.yaml", 9, 60});  // named twice in one expression
    bus.declare_input("motor.gait.bias_deg", tf);
    EXPECT_EQ(bus.readers(0).size(), 1u);
    EXPECT_EQ(bus.readers(0)[0].loc.str(), "s.yaml:9:40");
    EXPECT_EQ(bus.readers(1)[0].loc.str(), "s.yaml:9:5");
    EXPECT_EQ(neuroloop::core::wiring_table(bus),
              "channel              writer        readers                rate\n"
              "sense.eye.found      sensor 'eye'  transfer function 'ü'  10 Hz\n"
              "motor.gait.bias_deg  —             transfer function 'ü'  —\n");
}

TEST(wiring, unread_outputs_reports_only_what_the_scene_names) {
    neuroloop::core::signal_bus bus;
    const neuroloop::core::source_loc dvs_at{"s.yaml", 3, 5}, gabor_at{"s.yaml", 4, 5}, out_at{"s.yaml", 7, 60};
    const auto dvs = bus.declare_component("sensor 'dvs'", dvs_at), gabor = bus.declare_component("sensor 'g'", gabor_at);
    const auto robot = bus.declare_component("robot 'r'", {"s.yaml", 2, 5}), tf = bus.declare_component("transfer function 't'", {"s.yaml", 7, 5});
    bus.declare_output("sense.dvs.events", dvs, 0, dvs_at);
    bus.declare_output("sense.dvs.alpha_left", dvs, 0, dvs_at);
    bus.declare_output("sense.g.p0", gabor, 0, gabor_at);
    bus.declare_output("sense.g.p1", gabor, 0, gabor_at);
    bus.declare_output("world.r.imu.roll", robot);
    bus.declare_output("t.out", tf, 0, out_at);
    bus.declare_input("sense.g.p1", tf);
    EXPECT_EQ(neuroloop::core::unread_outputs(bus),
              (std::vector<std::string>{"s.yaml:3:5: warning: sensor 'dvs' writes 2 signals ('sense.dvs.events', …), none of which anything reads",
                                        "s.yaml:7:60: warning: transfer function 't' writes 't.out', which nothing reads"}));
}
