#pragma once
// A robot as its URDF or SDF describes it: links with inertia and geometry, joints with limits, in
// parent-before-child order. Immutable description; the ODE bodies are built from it.
#include <array>
#include <cmath>
#include <memory>
#include <optional>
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
    std::optional<std::array<float, 4>> rgba;  ///< the file's own colour (its largest part's material), if it has one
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

/// Revolute, continuous and prismatic joints have a motor; ball, universal (two axes), revolute2
/// (ODE's hinge-2) and floating joints are passive; fixed joints merge their links into one body.
enum class joint_kind { revolute, continuous, prismatic, fixed, ball, universal, revolute2, floating };

/// A joint that follows another (URDF <mimic>): q = multiplier · q_leader + offset.
struct joint_mimic {
    int leader = -1;  ///< joint index
    double multiplier = 1, offset = 0;
};

struct joint_model {
    std::string name;
    joint_kind kind = joint_kind::fixed;
    int parent = -1, child = -1;  ///< link indices
    transform origin = transform::Identity();  ///< child link frame in the parent link frame at q = 0
    /// Where the joint sits in its child link's frame: the identity in URDF, any pose in SDF.
    Eigen::Vector3d anchor{0, 0, 0};
    Eigen::Vector3d axis{1, 0, 0}, axis2{0, 1, 0};  ///< in the child link frame (axis2: universal, revolute2)
    /// Position limits (revolute, prismatic); infinite where the file gives none.
    double lower = -INFINITY, upper = INFINITY;
    /// N·m or N, rad/s or m/s; infinite (the controller's gains alone bound it) where not given.
    double effort = INFINITY, velocity = INFINITY;
    double damping = 0, friction = 0;  ///< <dynamics>: N·m·s/rad and N·m (or N·s/m and N)
    joint_mimic mimic;
    bool closes_loop = false;  ///< joins two links the tree places already (listed after the tree's joints)
    core::source_loc loc;  ///< the element in the robot file
    /// Has a motor, commanded through cmd.<robot>.<joint> unless it mimics another.
    bool actuated() const { return kind == joint_kind::revolute || kind == joint_kind::continuous || kind == joint_kind::prismatic; }
    bool commanded() const { return actuated() && mimic.leader < 0; }
    bool limited() const { return std::isfinite(lower) || std::isfinite(upper); }
};

struct robot_model {
    std::string name, file;
    std::vector<link_model> links;
    std::vector<joint_model> joints;  ///< parent before child, then the joints that close loops
    int root = 0;
    /// The root link in the model's frame, which a scene places: the identity in URDF; an SDF
    /// model's links have poses of their own in it.
    transform root_in_model = transform::Identity();
    int link_index(const std::string& name) const;
    int joint_index(const std::string& name) const;
};

/// Reads a URDF with urdfdom and its meshes with assimp; errors name `referenced_at` and the file.
/// Mesh URIs are resolved by resolve_model_path with `search_path`.
robot_model load_urdf(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& search_path = {});

/// Reads the one <model> of an SDF file with libsdformat, as load_urdf reads a URDF; its
/// <include>s and mesh URIs are resolved by resolve_model_path.
robot_model load_sdf(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& search_path = {});

/// load_sdf for a .sdf file or a Gazebo model folder, load_urdf for .urdf (or .xml), a .xacro
/// file through Debian's xacro; `file` may be a URI (model://name, package://name/…).
robot_model load_robot_model(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& search_path = {});

/// The file `uri` names, as ROS and Gazebo resolve it:
/// - a plain or file:// path, relative to `model_file`'s folder;
/// - package://name/… in the package whose package.xml <name> is `name`, found in a folder of
///   `search_path`, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH (its share/ folder);
/// - model://name/… in the folder `name` of `search_path`, GZ_SIM_RESOURCE_PATH,
///   GAZEBO_MODEL_PATH or SDF_PATH.
/// Not found is an error at `at` listing what was searched.
std::string resolve_model_path(const std::string& uri, const std::string& model_file, const std::vector<std::string>& search_path, const core::source_loc& at);

/// Reads a mesh file (OBJ, STL, DAE, …) with assimp, scaled, in the robot's Z-up metres: a
/// Collada file's <up_axis> and <unit> are applied as Gazebo applies them; throws input_error
/// at `loc`.
std::shared_ptr<const triangle_mesh> load_mesh(const std::string& file, const Eigen::Vector3d& scale, const core::source_loc& loc);

}  // namespace neuroloop::world
