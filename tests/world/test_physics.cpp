// The ODE world against analytic mechanics: a physical pendulum's period, a position
// controller's set point, and bodies merged across fixed joints keeping the URDF's mass.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::world {
namespace {

// A solid ball of 2 kg, radius 5 cm, on a massless rod of 0.5 m, hinged about y at 1 m above the ground.
std::string pendulum_urdf(double effort) {
    return fmt::format(R"(<robot name="pendulum">
  <link name="world"/>
  <joint name="hinge" type="continuous">
    <parent link="world"/><child link="bob"/>
    <origin xyz="0 0 1"/><axis xyz="0 1 0"/>
    <limit effort="{}" velocity="50"/>
  </joint>
  <link name="bob">
    <inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
      <inertia ixx="2e-3" iyy="2e-3" izz="2e-3" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.5"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
</robot>)",
                       effort);
}

struct rig {
    core::signal_bus bus;
    std::unique_ptr<world> w;
    std::size_t angle;
    rig(const std::string& urdf, double q0_rad, joint_control control, int iterations = 50) {
        world_spec spec;
        spec.physics.step = 250;
        spec.physics.solver_iterations = iterations;
        robot_spec r;
        r.name = "p";
        r.urdf = urdf;
        r.initial_rad = {{"hinge", q0_rad}};
        r.default_control = control;
        spec.robots.push_back(r);
        w = std::make_unique<world>(spec, 1000, 1, bus);
        bus.publish();
        angle = *bus.find("world.p.hinge.angle");
    }
    double step(core::tick t) {
        w->advance(t, bus);
        bus.publish();
        return bus.read(angle);
    }
};

}  // namespace

TEST(Physics, pendulum_period_matches_the_physical_pendulum) {
    test::temp_dir d;
    const double q0 = 0.1, m = 2, L = 0.5, g = 9.81;
    // an effort limit of ~0 leaves the joint free: the motor cannot hold it
    rig r(d.file("p.urdf", pendulum_urdf(1e-9)), q0, {control_kind::velocity, 0, 0, 0});
    std::vector<double> crossings;
    double prev = q0;
    for (core::tick t = 1000; t <= 5'000'000 && crossings.size() < 5; t += 1000) {
        const double q = r.step(t);
        if (prev > 0 && q <= 0) crossings.push_back(core::to_s(t) - 1e-3 * q / (q - prev));  // linear interpolation
        prev = q;
    }
    ASSERT_GE(crossings.size(), 3u);
    const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    const double inertia = m * L * L + 2e-3;
    const double expected = 2 * M_PI * std::sqrt(inertia / (m * g * L)) * (1 + q0 * q0 / 16);
    EXPECT_NEAR(period, expected, 2e-3 * expected) << "ODE period " << period << " s, analytic " << expected << " s";
}

TEST(Physics, position_control_holds_the_commanded_angle_against_gravity) {
    test::temp_dir d;
    rig r(d.file("p.urdf", pendulum_urdf(20)), 0, {control_kind::position, 20, 0, 0});
    const auto cmd = *r.bus.find("cmd.p.hinge");
    r.bus.write(cmd, 0.6);
    r.bus.publish();
    double q = 0;
    for (core::tick t = 1000; t <= 1'000'000; t += 1000) q = r.step(t);
    EXPECT_NEAR(q, 0.6, 1e-3);
}

TEST(Physics, effort_limit_caps_the_torque) {
    // holding the bob horizontal needs m g L = 9.81 N·m; a 5 N·m motor lets it fall with the
    // angular acceleration (5 − m g L) / I about the hinge
    test::temp_dir d;
    rig r(d.file("p.urdf", pendulum_urdf(5)), M_PI / 2, {control_kind::position, 20, 0, 0});
    r.bus.write(*r.bus.find("cmd.p.hinge"), M_PI / 2);
    r.bus.publish();
    double q = 0;
    for (core::tick t = 1000; t <= 50'000; t += 1000) q = r.step(t);
    const double alpha = (5 - 2 * 9.81 * 0.5) / (2 * 0.25 + 2e-3), t = 0.05;
    EXPECT_NEAR(q - M_PI / 2, 0.5 * alpha * t * t, 0.05 * std::abs(0.5 * alpha * t * t));
}

TEST(Physics, urdf_models_keep_their_mass_and_joints) {
    const auto snake = load_urdf(test::source("models/neurosnake/neurosnake.urdf"), {});
    double mass = 0;
    for (const auto& l : snake.links) mass += l.mass;
    EXPECT_NEAR(mass, 2.0, 0.01);
    int lateral = 0, dorsal = 0;
    for (int n = 1; n <= 13; ++n) {
        const int j = snake.joint_index("joint_" + std::to_string(n));
        ASSERT_GE(j, 0) << n;
        const auto& axis = snake.joints[j].axis;
        (std::abs(axis.z()) > 0.99 ? lateral : dorsal) += 1;
        EXPECT_NEAR(std::abs(axis.z()) > 0.99 ? 1 : std::abs(axis.y()), 1, 1e-9) << n;
    }
    EXPECT_EQ(lateral, 7);
    EXPECT_EQ(dorsal, 6);
}

TEST(Physics, a_joint_ode_cannot_build_is_an_input_error_at_its_line_in_the_urdf) {
    test::temp_dir d;
    const std::string f = d.file("bad.urdf", "<robot name='x'><link name='a'/>\n  <joint name='j' type='planar'><parent link='a'/><child link='b'/></joint><link name='b'/></robot>");
    try {
        load_urdf(f, {"scene.yaml", 3, 7});
        FAIL() << "no error";
    } catch (const core::input_error& e) {
        EXPECT_NE(std::string(e.what()).find(f + ":2:3: "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("planar"), std::string::npos) << e.what();
    }
}

}  // namespace neuroloop::world

namespace neuroloop::world {

TEST(Physics, a_resting_block_feels_its_weight_and_one_g_up) {
    // a 2 kg block on the ground: touch = m g, the IMU's proper acceleration = +g along z; its
    // collision shape is a mesh (an ODE trimesh), so this also checks mesh collisions
    test::temp_dir d;
    d.file("cube.obj", "v -0.1 -0.1 -0.1\nv 0.1 -0.1 -0.1\nv 0.1 0.1 -0.1\nv -0.1 0.1 -0.1\nv -0.1 -0.1 0.1\nv 0.1 -0.1 0.1\nv 0.1 0.1 0.1\nv -0.1 0.1 0.1\n"
                       "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
    const auto urdf = d.file("block.urdf", R"(<robot name="block"><link name="block">
  <inertial><mass value="2"/><inertia ixx="0.0133" iyy="0.0133" izz="0.0133" ixy="0" ixz="0" iyz="0"/></inertial>
  <collision><geometry><mesh filename="cube.obj"/></geometry></collision></link></robot>)");
    world_spec spec;
    object_spec ground;
    ground.name = "floor", ground.kind = "ground";
    spec.objects.push_back(ground);
    robot_spec r;
    r.name = "b", r.urdf = urdf, r.xyz_m = {0, 0, 0.12}, r.touch_links = {"block"};
    spec.robots.push_back(r);
    core::signal_bus bus;
    world w(spec, 1000, 1, bus);
    for (core::tick t = 1000; t <= 1'000'000; t += 1000) w.advance(t, bus), bus.publish();
    EXPECT_NEAR(bus.read(*bus.find("world.b.block.touch")), 2 * 9.81, 0.05 * 2 * 9.81);
    EXPECT_NEAR(bus.read(*bus.find("world.b.imu.az")), 9.81, 0.05);
    EXPECT_NEAR(bus.read(*bus.find("world.b.pos.z")), 0.1, 2e-3);  // resting on its faces
    EXPECT_NEAR(bus.read(*bus.find("world.b.imu.roll")), 0, 1e-3);
}

TEST(Physics, a_pole_that_reports_touch_feels_what_rests_on_it) {
    // a 2 kg box on top of a 0.5 m pole: the pole (static scenery) reads what the box does, about
    // m g (a sum of the contacts' magnitudes, which their small sideways parts push above it),
    // and the box's centre of mass sits 0.1 m above the pole's top
    test::temp_dir d;
    const auto urdf = d.file("box.urdf", R"(<robot name="box"><link name="box">
  <inertial><mass value="2"/><inertia ixx="0.0133" iyy="0.0133" izz="0.0133" ixy="0" ixz="0" iyz="0"/></inertial>
  <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link></robot>)");
    world_spec spec;
    object_spec pole;
    pole.name = "pole", pole.kind = "pole";
    pole.settings = {{"radius_m", {"0.08", {}}}, {"height_m", {"0.5", {}}}, {"touch", {"true", {}}}};
    spec.objects.push_back(pole);
    robot_spec r;
    r.name = "b", r.urdf = urdf, r.xyz_m = {0, 0, 0.61}, r.touch_links = {"box"};
    spec.robots.push_back(r);
    core::signal_bus bus;
    world w(spec, 1000, 1, bus);
    for (core::tick t = 1000; t <= 1'000'000; t += 1000) w.advance(t, bus), bus.publish();
    EXPECT_NEAR(bus.read(*bus.find("world.pole.touch")), 2 * 9.81, 0.1 * 2 * 9.81);
    EXPECT_DOUBLE_EQ(bus.read(*bus.find("world.pole.touch")), bus.read(*bus.find("world.b.box.touch")));
    EXPECT_NEAR(bus.read(*bus.find("world.b.com.z")), 0.6, 2e-3);
    EXPECT_EQ(bus.read(*bus.find("world.pole.pos.x")), 0);
}

}  // namespace neuroloop::world

namespace neuroloop::world {

TEST(Physics, virtual_version_and_vergence_drive_the_snake_eyes) {
    world_spec spec;
    robot_spec r;
    r.name = "snake", r.urdf = test::source("models/neurosnake/neurosnake.urdf"), r.xyz_m = {0, 0, 0.031};
    r.virtual_joints = {{"eye_version", {{"eye_pan_left", 1}, {"eye_pan_right", 1}}}, {"eye_vergence", {{"eye_pan_left", 0.5}, {"eye_pan_right", -0.5}}}};
    spec.robots.push_back(r);
    object_spec ground;
    ground.name = "floor", ground.kind = "ground";
    spec.objects.push_back(ground);
    core::signal_bus bus;
    world w(spec, 1000, 1, bus);
    bus.write(*bus.find("cmd.snake.eye_version"), 0.3);
    bus.write(*bus.find("cmd.snake.eye_vergence"), -0.1);
    bus.publish();
    for (core::tick t = 1000; t <= 1'000'000; t += 1000) w.advance(t, bus), bus.publish();
    EXPECT_NEAR(bus.read(*bus.find("world.snake.eye_pan_left.angle")), 0.25, 2e-3);   // v + g/2
    EXPECT_NEAR(bus.read(*bus.find("world.snake.eye_pan_right.angle")), 0.35, 2e-3);  // v − g/2
    EXPECT_NEAR(bus.read(*bus.find("world.snake.eye_version.angle")), 0.3, 2e-3);
    EXPECT_NEAR(bus.read(*bus.find("world.snake.eye_vergence.angle")), -0.1, 2e-3);
}

}  // namespace neuroloop::world
