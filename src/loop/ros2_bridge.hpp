#pragma once
// A trial's `ros2:` section (or `run --ros2`): between loop steps, at the section's rate in
// simulated time, /clock, each robot's /<robot>/joint_states and /tf of its links go out as
// ROS 2 topics, and each robot camera's frames as /<camera>/image_raw with its camera_info as
// they are delivered; /<robot>/joint_commands (std_msgs/Float64MultiArray, one value per commanded
// joint, in joint_states' order of them) comes in and sets the robot's joint commands, which hold
// until the next message. A joint that a motor program or transfer function drives is not
// commanded from ROS 2. A camera whose source is `ros2:TOPIC` sees that sensor_msgs/Image topic's
// frames, each at the first step after it arrives, as a device's would be. An external robot
// (world_spec.hpp) is the reverse: its joint states come in and its commands go out. The DDS side is a plugin (include/neuroloop/ros2/plugin_api.hpp)
// loaded here, so that a trial without the section loads no DDS.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "neuroloop/loop/trial_state.hpp"
#include "neuroloop/ros2/plugin_api.hpp"
#include "neuroloop/scenario/scenario.hpp"
#include "neuroloop/sense/frame_inbox.hpp"

namespace neuroloop::loop {

class ros2_bridge {
public:
    /// Loads the plugin, joins the domain and claims the command channels no other component
    /// writes. Throws input_error at the section when the plugin or DDS is not there.
    ros2_bridge(const scenario::ros2_spec& spec, trial_state& state);
    ~ros2_bridge();
    ros2_bridge(const ros2_bridge&) = delete;
    ros2_bridge& operator=(const ros2_bridge&) = delete;

    /// After each loop step: publishes what is due and applies the commands that came.
    void between_steps(trial_state& state);
    neuroloop_ros2_counts counts() const;

private:
    /// Topics and channels of the scene's robots, cameras and signals.
    void connect(const scenario::ros2_spec& spec, trial_state& state);
    struct robot {
        std::string name;
        int index = -1;  ///< the plugin's
        std::vector<std::size_t> angle, velocity, command;  ///< bus channels
        std::vector<std::size_t> imu;  ///< world.<robot>.imu.{roll, pitch, yaw, wx, wy, wz, ax, ay, az}, when it has them
        std::vector<std::string> links;
        std::vector<double> q, v, poses, received;
    };
    void* lib_ = nullptr;
    const neuroloop_ros2_api* api_ = nullptr;
    void* bridge_ = nullptr;
    double rate_hz_;
    std::vector<robot> robots_;
    struct camera {
        std::size_t rig_index;
        int index = -1;
        cv::Mat rgb;
    };
    std::vector<camera> cameras_;
    struct image_input {
        sense::frame_inbox* inbox;
        int index = -1;
        std::vector<unsigned char> rgb;
    };
    std::vector<image_input> inputs_;
    struct external_robot {
        int index = -1;
        std::vector<std::size_t> angle, velocity, command;
        std::vector<double> q, v, cmd;
    };
    std::vector<external_robot> externals_;
    std::vector<std::pair<std::size_t, int>> signals_;  ///< bus channel, the plugin's index
};

}  // namespace neuroloop::loop
