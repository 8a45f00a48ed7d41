#pragma once
// A robot as its URDF or SDF describes it: links with inertia and geometry, joints with limits, in
// parent-before-child order. Immutable description; the ODE bodies are built from it.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "neuroloop/core/error.hpp"

namespace neuroloop::world {

using transform = Eigen::Isometry3d;

/// A triangle mesh in metres (after the URDF scale), shared by every shape that uses it.
struct triangle_mesh {
    std::string file;  ///< where it was read from
    std::vector<Eigen::Vector3f> positions, normals;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

enum class shape_kind { box, cylinder, sphere, mesh };

struct shape {
    shape_kind kind = shape_kind::box;
    Eigen::Vector3d size{0, 0, 0};  ///< box: full extents; cylinder: radius, length (along z); sphere: radius
    std::shared_ptr<const triangle_mesh> mesh;
    transform origin = transform::Identity();  ///< in the link frame
    std::array<float, 4> rgba{0.8f, 0.8f, 0.8f, 1};
};

struct link_model {
    std::string name;
    double mass = 0;
    transform inertial = transform::Identity();  ///< centre of mass and principal frame in the link frame
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre of mass, in the inertial frame
    std::vector<shape> visuals, collisions;
};

enum class joint_kind { revolute, continuous, prismatic, fixed };

struct joint_model {
    std::string name;
    joint_kind kind = joint_kind::fixed;
    int parent = -1, child = -1;  ///< link indices
    transform origin = transform::Identity();  ///< child link frame in the parent link frame at q = 0
    Eigen::Vector3d axis{1, 0, 0};             ///< in the joint (child) frame
    double lower = 0, upper = 0;               ///< position limits (revolute, prismatic)
    double effort = 0, velocity = 0;           ///< N·m or N, rad/s or m/s
    bool actuated() const { return kind != joint_kind::fixed; }
};

struct robot_model {
    std::string name, file;
    std::vector<link_model> links;
    std::vector<joint_model> joints;  ///< parent before child
    int root = 0;
    int link_index(const std::string& name) const;
    int joint_index(const std::string& name) const;
};

/// Reads a URDF with urdfdom and its meshes with assimp; errors name `referenced_at` and the file.
/// `package://name/…` mesh paths are looked up in `package_path`, then in ROS_PACKAGE_PATH.
robot_model load_urdf(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& package_path = {});

/// Reads the one <model> of an SDF file with libsdformat, as load_urdf reads a URDF.
robot_model load_sdf(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& package_path = {});

/// load_sdf for a .sdf file, load_urdf for .urdf (or .xml).
robot_model load_robot_model(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& package_path = {});

/// The file a model's mesh `uri` names: relative to `model_file`, file://, or package://name/…
/// searched in `package_path` then ROS_PACKAGE_PATH; a package not found is an error at `at`
/// listing what was searched.
std::string resolve_model_path(const std::string& uri, const std::string& model_file, const std::vector<std::string>& package_path, const core::source_loc& at);

/// Reads a mesh file (OBJ, STL, DAE, …) with assimp, scaled; throws input_error at `loc`.
std::shared_ptr<const triangle_mesh> load_mesh(const std::string& file, const Eigen::Vector3d& scale, const core::source_loc& loc);

}  // namespace neuroloop::world
