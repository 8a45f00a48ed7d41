#pragma once
// A camera of the scene: on a robot link (the robot's eyes) or placed in the world looking at a
// point (the observer that films the trial). Each renders at its own rate; a camera may instead
// read a video file or a camera device (live input).
#include <array>
#include <string>

#include "neuroloop/core/error.hpp"

namespace neuroloop::render {

struct camera_spec {
    std::string name;
    std::string robot, link;             ///< attached to this link, or empty for a placed camera
    std::array<double, 3> rpy_rad{0, 0, 0};  ///< the camera's turn relative to its link (a mount's tilt)
    std::array<double, 3> xyz_m{2, -2, 1}, look_at_m{0, 0, 0.2};  ///< a placed camera
    /// A placed camera that follows this robot: it keeps its offset from xyz_m to look_at_m and
    /// looks at the robot's centre (of its bounds), moving as a first-order lag of follow_lag_s
    /// behind it so the video does not shake with the robot's steps.
    std::string follow;
    double follow_lag_s = 0.7;
    int width = 160, height = 160;
    double hfov_deg = 60;
    double rate_hz = 10;
    bool floor = true;
    std::string source;                  ///< a video file, device number or browser_source instead of rendering
    /// The source of a camera whose frames a browser sends to the live page's server.
    static constexpr const char* browser_source = "browser";
    /// The source prefix of a camera that reads a ROS 2 image topic ("ros2:/camera/image_raw").
    static constexpr const char* ros2_source_prefix = "ros2:";
    /// Frames come from outside the process as they arrive (a browser's, a ROS 2 topic's), not from a file or device.
    bool pushed() const { return source == browser_source || source.starts_with(ros2_source_prefix); }
    core::source_loc loc, robot_loc, rate_loc, source_loc;
};

}  // namespace neuroloop::render
