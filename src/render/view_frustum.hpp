#pragma once
// What a camera cannot see: a sphere around each visual, tested against the view's frustum
// before its geometry goes to OpenGL. A robot's camera looks away from most of its robot (the
// dog's body behind its nose camera, the snake's modules behind its head), and llvmpipe would
// otherwise transform and light all of their vertices in every frame only to clip them. A
// visual wholly outside the frustum draws no pixel, so skipping it changes none.
#include <map>
#include <memory>

#include "neuroloop/world/robot_model.hpp"
#include "neuroloop/world/visual.hpp"

namespace neuroloop::render {

struct bounding_sphere {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< in the visual's own frame
    double radius = 0;
};

/// Spheres around the unit primitives as the scene scales them, and around each mesh's vertices
/// (computed once a mesh).
class visual_bounds {
public:
    bounding_sphere of(const world::shape& s);

private:
    std::map<std::shared_ptr<const world::triangle_mesh>, bounding_sphere> meshes_;  ///< kept alive, as gl_scene's lists
};

/// glFrustum(−right, right, −top, top, near, far) seen from `eye_from_world` (OpenGL's eye
/// frame, looking down −z).
class view_frustum {
public:
    view_frustum(const world::transform& eye_from_world, double right, double top, double near, double far);
    /// Whether a sphere at `centre` (world frame) lies wholly outside.
    bool misses(const Eigen::Vector3d& centre, double radius) const;

private:
    world::transform eye_from_world_;
    double near_, far_;
    Eigen::Vector2d x_side_, y_side_;  ///< unit normals (across, along −z) of the side planes
};

}  // namespace neuroloop::render
