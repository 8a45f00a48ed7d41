#pragma once
// What a scenario asks of the world: physics settings, URDF robots with their controllers and
// sensors, and objects (static bodies such as ground, walls and poles; scripted ones such as
// moving targets and blinking LEDs). The scenario module fills it; no YAML reaches this module.
#include <array>
#include <string>
#include <vector>

#include "neuroloop/core/settings.hpp"
#include "neuroloop/core/ticks.hpp"

namespace neuroloop::world {

struct physics_spec {
    core::tick step = 500;  ///< physics substep; divides the loop step
    core::source_loc step_loc;
    std::array<double, 3> gravity{0, 0, -9.81};
    int solver_iterations = 50;
    double erp = 0.2, cfm = 1e-6;               ///< joint error reduction and constraint force mixing
    double friction = 0.9;                      ///< Coulomb μ of every contact
    double contact_erp = 0.2, contact_cfm = 1e-5;  ///< softness of contacts
    double max_speed_mps = 50;                  ///< a body faster than this is a blow-up (exit 3)
};

enum class control_kind { position, velocity, passive };

/// A joint controller: position → PID → velocity command, or a velocity command directly; the
/// command drives ODE's joint motor with the URDF effort as its force limit. A passive joint has
/// no motor: only its file's <dynamics> friction and damping act on it.
struct joint_control {
    control_kind kind = control_kind::position;
    double kp = 20, ki = 0, kd = 0;  ///< position gains: (rad/s) per rad, per rad·s, per rad/s
    double max_effort = 1000;        ///< N·m or N, where the model file gives no effort limit
};

/// A joint the robot does not have, commanded as a linear combination of real ones (the
/// NeuroSnake's eye version and vergence): each named joint's target is Σ coefficient · command.
struct virtual_joint {
    std::string name;
    std::vector<std::pair<std::string, double>> coefficients;  ///< real joint → coefficient
};

struct robot_spec {
    std::string name, urdf;  ///< urdf: the model file, URDF or SDF by its extension
    core::source_loc loc, urdf_loc;
    std::array<double, 3> xyz_m{0, 0, 0}, rpy_rad{0, 0, 0};
    std::vector<std::pair<std::string, double>> initial_rad;  ///< joint → initial angle (and target)
    core::source_loc initial_loc;
    joint_control default_control;
    std::vector<std::pair<std::string, joint_control>> joint_controls;
    core::source_loc controls_loc;
    double sensor_rate_hz = 1000;  ///< encoders, IMU and touch
    core::source_loc sensor_rate_loc;
    std::vector<std::string> touch_links;
    core::source_loc touch_loc;
    std::vector<virtual_joint> virtual_joints;
    core::source_loc virtual_loc;
    bool self_collide = false;
    bool fixed_base = false;  ///< the root link welded where it starts, as a mounted robot
    double axial_friction = -1;  ///< μ along each link's x axis (the body axis of a snake); < 0: isotropic
};

/// A robot outside the simulation (`external: {joints: [...]}`): a real robot, or any ROS 2 node
/// that plays one. The world declares its joints' channels, as it would a simulated robot's, but
/// moves nothing: the ROS 2 bridge sets `world.<name>.<joint>.angle` and `.velocity` from the
/// robot's joint states and sends its `cmd.<name>.<joint>` as joint commands.
struct external_robot_spec {
    std::string name;
    std::vector<std::string> joints;
    core::source_loc loc;
};

/// One entry of an object's timeline (the actor's script): from at_s, do `action`; or, with
/// `when`, wait from at_s until a condition over the published signals holds and do it then.
struct timed_action {
    double at_s = 0;  ///< from t = 0, or with `after` from when the previous entry began [s]
    std::string action;
    core::settings settings;
    core::source_loc loc;
    bool after = false;
    std::string when;  ///< a muparser condition over signal names, true when not 0; empty: none
    core::source_loc when_loc;
    double timeout_s = 1e300;  ///< waited this long, the action starts anyway
    double within_s = 1e300;   ///< waited this long, the entry is skipped
};

struct object_spec {
    std::string name, kind;
    core::settings settings;
    std::vector<timed_action> script;
    core::source_loc loc, kind_loc;
};

struct world_spec {
    physics_spec physics;
    std::vector<robot_spec> robots;
    std::vector<external_robot_spec> external_robots;
    std::vector<object_spec> objects;
    std::vector<std::string> package_path;  ///< folders of packages that package:// mesh paths name
};

}  // namespace neuroloop::world
