#pragma once
// What the URDF and SDF loaders share: mesh files read once per path and scale, and the checks
// every robot_model passes whichever format described it.
#include <map>
#include <string>

#include "neuroloop/world/robot_model.hpp"

namespace neuroloop::world {

/// Meshes read once per (file, scale), however many links use them.
class mesh_cache {
public:
    /// A mesh shape (its size the bounding box) of `file` scaled; throws input_error at `loc`.
    shape mesh_shape(const std::string& file, const Eigen::Vector3d& scale, const core::source_loc& loc);

private:
    std::map<std::string, std::shared_ptr<const triangle_mesh>> meshes_;
};

/// A movable joint needs a non-zero axis (normalised here), positive effort and velocity limits,
/// and lower < upper where it has position limits; errors are at `at`, naming `file`.
void check_joint(joint_model& j, const core::source_loc& at, const std::string& file);

/// A mass, inertia, origin, size or scaled mesh that is not finite (a finite number that
/// overflows once scaled or combined) would reach ODE, which aborts on it or diverges.
void require_finite(const robot_model& r, const core::source_loc& at);

}  // namespace neuroloop::world
