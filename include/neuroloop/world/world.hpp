#pragma once
// The world: URDF robots in an ODE rigid-body simulation, static scenery (ground, boxes,
// poles) and scripted objects whose state is a function of time (targets moving on a sine,
// blinking LEDs). It advances in fixed physics substeps inside each loop step, reads joint
// commands `cmd.<robot>.<joint>` from the signal bus and publishes what its sensors measure:
//   world.<robot>.<joint>.angle / .velocity      encoders (rad, rad/s)
//   world.<robot>.imu.roll … yaw, wx … wz, ax … az   the root link's IMU (rad, rad/s, m/s²)
//   world.<robot>.pos.x / .y / .z               the root link's position (m)
//   world.<robot>.<link>.touch                  contact force on a touch link (N)
//   world.<object>.…                            what scripted objects publish
#include <memory>
#include <string>
#include <vector>

#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/core/ticks.hpp"
#include "neuroloop/world/robot_model.hpp"
#include "neuroloop/world/visual.hpp"
#include "neuroloop/world/world_spec.hpp"

namespace neuroloop::world {

/// Something an object did (an actor raised a bat), for events.csv.
struct world_event {
    double t_ms;
    std::string source, event, detail;
};

class world {
public:
    /// Builds robots and objects and declares their channels on `bus`; throws input_error.
    world(const world_spec& spec, core::tick loop_step, std::uint64_t seed, core::signal_bus& bus);
    ~world();
    world(const world&) = delete;
    world& operator=(const world&) = delete;

    /// Binds what objects read of the signals other components publish (an actor's `when`
    /// conditions): called once every component has declared its channels, before the first
    /// advance. Throws input_error naming the scene's file:line:col.
    void connect(core::signal_bus& bus);

    /// Advances from the previous time to t (the end of the step) and writes the sensor channels.
    /// A blow-up stops the physics and is reported by failure(), as it runs on a worker thread.
    void advance(core::tick t, core::signal_bus& bus);
    /// Empty, or which body failed and how ("world.<robot>.<link>: …").
    const std::string& failure() const;
    bool empty() const;

    std::vector<std::string> robot_names() const;
    /// The robots outside the simulation, whose channels the world declared (external_robot_spec).
    const std::vector<external_robot_spec>& external_robots() const { return external_; }
    /// The movable joints of a robot, in the order of its commands; empty for an unknown robot.
    std::vector<std::string> joint_names(const std::string& robot) const;
    /// World pose of a robot's link frame.
    transform link_pose(const std::string& robot, const std::string& link) const;
    const robot_model* robot_model_of(const std::string& robot) const;

    /// Wall seconds spent in ODE's own collide and solve calls during advance().
    double ode_seconds() const;

    /// Replaces `out` with how the scene looks now: every robot link's visuals and every object's.
    void visuals(std::vector<visual>& out) const;
    /// What objects did during the advances since the last call; the caller clears it.
    std::vector<world_event>& events();

private:
    struct impl;
    std::unique_ptr<impl> impl_;
    std::vector<external_robot_spec> external_;
};

/// Names of the registered object kinds.
std::vector<std::string> object_kinds();

}  // namespace neuroloop::world
