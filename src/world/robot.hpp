#pragma once
// One URDF robot in the ODE world. Links joined by fixed joints become one rigid body (ODE's
// fixed joint is soft; a merged body is exact); every other joint is an ODE hinge or slider
// whose motor is driven by a joint controller. Bodies sit at their centres of mass, as ODE
// requires; each link keeps its frame's offset from its body.
#include <string>
#include <vector>

#include <ode/ode.h>

#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/world/robot_model.hpp"
#include "neuroloop/world/world_spec.hpp"
#include "physics.hpp"

namespace neuroloop::world {

class robot {
public:
    /// Sensed every loop_step at most, which with the sensor rate gives how often it writes.
    robot(const robot_spec& spec, robot_model model, int index, physics& ph, core::signal_bus& bus, core::tick loop_step);
    ~robot();
    robot(const robot&) = delete;
    robot& operator=(const robot&) = delete;

    const std::string& name() const { return spec_.name; }
    const robot_model& model() const { return model_; }
    /// Joint names in command order (the actuated joints, parent before child).
    std::vector<std::string> joint_names() const;

    /// Reads the published commands and sets each joint motor for the next substep of dt; a
    /// command that is not finite holds its joint and is noted on the bus, at t_ms.
    void control(core::signal_bus& bus, double dt, double t_ms);
    /// Publishes encoders, IMU, touch and the base pose, if due at t.
    void sense(core::tick t, const physics& ph, core::signal_bus& bus);
    /// An empty string, or the first body that is not finite or faster than max_speed.
    std::string check(double max_speed) const;

    transform link_pose(int link) const;
    double joint_angle(std::size_t i) const;
    double joint_velocity(std::size_t i) const;

private:
    struct body_part {
        dBodyID body;
        std::string name;  ///< the link whose frame the body carries
    };
    struct actuator {
        std::size_t joint;  ///< in model_.joints
        dJointID id;
        bool hinge;
        double offset;  ///< the angle at which the joint was attached
        joint_control control;
        std::size_t command, angle_out, velocity_out;
        double integral = 0, previous_error = 0;
        std::vector<std::pair<std::size_t, double>> composed;  ///< virtual commands and coefficients, if any
        std::size_t leader;  ///< the actuator a mimic joint follows, or no_command
    };
    static constexpr std::size_t no_command = static_cast<std::size_t>(-1);
    struct virtual_readout {
        std::size_t out;
        std::vector<std::pair<std::size_t, double>> weights;  ///< actuator → weight (the pseudo-inverse)
    };
    struct touch_sensor {
        int slot;
        std::size_t out;
    };

    void build_bodies(physics& ph, const std::vector<transform>& link_world, int index);
    void build_joints(physics& ph, const std::vector<transform>& link_world, const std::vector<double>& q0, core::signal_bus& bus);
    void declare_sensors(physics& ph, core::signal_bus& bus);
    void declare_virtual_joints(core::signal_bus& bus);

    robot_spec spec_;
    robot_model model_;
    std::vector<body_part> bodies_;
    std::vector<int> body_of_link_;
    std::vector<transform> body_to_link_;
    std::vector<actuator> actuators_;
    std::vector<touch_sensor> touch_;
    std::vector<virtual_readout> virtual_;
    std::vector<dGeomID> geoms_;
    std::vector<int> geom_link_;
    std::vector<dTriMeshDataID> trimesh_data_;  ///< outlive their geoms, so destroyed after them
    std::vector<std::vector<float>> trimesh_vertices_;
    std::vector<std::vector<dTriIndex>> trimesh_indices_;
    core::tick sense_period_;
    core::signal_bus::component me_;  ///< the writer of the robot's world.<name>.… signals
    std::size_t pose_out_, com_out_, imu_out_;
    Eigen::Vector3d last_velocity_{0, 0, 0};
    core::tick last_sense_ = 0;
};

}  // namespace neuroloop::world
