#pragma once
// Keeping a robot in the observer's frame: the robot's extent as the corners of its link
// visuals' bounding boxes, where they fall in a camera's image, and the default observer chosen
// from them when a scene places none.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/types.hpp>

#include "neuroloop/render/camera.hpp"
#include "neuroloop/render/renderer.hpp"
#include "neuroloop/world/world.hpp"

namespace neuroloop::loop {

/// The corners of a robot's link visuals' bounding boxes, each in its link's frame: moved with
/// the links and projected, they bound the robot in an image whatever its posture.
class robot_outline {
public:
    robot_outline(const world::world& w, const std::string& robot);
    /// The corners in the world as the robot stands now (allocation-free after the first call).
    void corners(const world::world& w, std::vector<Eigen::Vector3d>& out) const;

private:
    std::string robot_;
    std::vector<std::pair<std::string, std::vector<Eigen::Vector3d>>> links_;  ///< link name, corners in it
};

/// The image rectangle the points in front of the camera project into (not clipped to the
/// image), or nothing when none is in front.
std::optional<cv::Rect2d> projected_box(const render::camera_view& view, const std::vector<Eigen::Vector3d>& points);

/// The camera of a scene with robots but no camera to film: it follows the first robot
/// (camera_spec::follow), from its right side, higher up and further behind the flatter the
/// robot is (a snake's undulation shows from above, a dog's posture from the side), at the
/// distance where the robot's bounds span 0.4 of the frame's height as it stands at the start.
render::camera_spec default_observer(const world::world& w);

/// The pose of a camera at `from` looking at `to`, upright.
world::transform looking(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace neuroloop::loop
