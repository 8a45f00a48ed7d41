#pragma once
// What the URDF and SDF loaders share: mesh files read once per path and scale, and the checks
// every robot_model passes whichever format described it.
#include <map>
#include <optional>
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

/// A movable joint needs a non-zero axis (normalised here), effort and velocity limits that are
/// not negative, and lower <= upper where it has position limits; errors are at the joint's
/// element.
void check_joint(joint_model& j);

/// Where package://, model:// and file:// URIs lead (resolve_model_path): the folders searched
/// are read from the environment once, and packages are indexed by their package.xml names the
/// first time one is asked for.
class uri_resolver {
public:
    explicit uri_resolver(std::vector<std::string> search_path);
    /// The path `uri` names, relative to `model_file`'s folder where it is relative; nullopt
    /// where the package or model is found nowhere.
    std::optional<std::string> find(const std::string& uri, const std::string& model_file);
    /// find(), or an input_error at `at` listing what was searched.
    std::string resolve(const std::string& uri, const std::string& model_file, const core::source_loc& at);

private:
    std::vector<std::string> package_roots_, model_roots_;
    std::optional<std::map<std::string, std::string>> packages_;  ///< package.xml name → folder
};

/// A mass, inertia, origin, size or scaled mesh that is not finite (a finite number that
/// overflows once scaled or combined) would reach ODE, which aborts on it or diverges.
void require_finite(const robot_model& r, const core::source_loc& at);

}  // namespace neuroloop::world
