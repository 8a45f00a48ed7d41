// Robot model files: the format chosen by extension, `package://` paths found on a search path
// (the scene's package_path, then ROS_PACKAGE_PATH, as ROS looks packages up), and the checks
// both formats share.
#include "model_files.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace neuroloop::world {

namespace fs = std::filesystem;

robot_model load_robot_model(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& package_path) {
    // any other name is read as URDF, as every robot file was before SDF: its errors (a directory,
    // a missing file, not XML) say what a URDF file should be
    if (fs::path(file).extension() == ".sdf") return load_sdf(file, referenced_at, package_path);
    return load_urdf(file, referenced_at, package_path);
}

std::string resolve_model_path(const std::string& uri, const std::string& model_file, const std::vector<std::string>& package_path, const core::source_loc& at) {
    std::string p = uri;
    if (p.rfind("file://", 0) == 0) p = p.substr(7);
    if (p.rfind("package://", 0) != 0) {
        const fs::path path(p);
        return path.is_absolute() ? p : (fs::path(model_file).parent_path() / path).lexically_normal().string();
    }
    const std::string rest = p.substr(10);
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash), inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::vector<std::string> searched = package_path;
    if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
        std::istringstream dirs(ros);
        for (std::string d; std::getline(dirs, d, ':');)
            if (!d.empty()) searched.push_back(d);
    }
    // a search path entry holds packages, or is the package itself (ROS accepts both)
    for (const auto& dir : searched) {
        const fs::path d = fs::path(dir).lexically_normal();
        if (!package.empty() && fs::is_directory(d / package)) return (d / package / inside).lexically_normal().string();
        const fs::path named = d.has_filename() ? d : d.parent_path();
        if (!package.empty() && named.filename() == package && fs::is_directory(d)) return (d / inside).lexically_normal().string();
    }
    throw core::input_error(at,
                            fmt::format("'{}': package '{}' not found; searched {}", core::echo(uri, 240), core::echo(package, 80),
                                        searched.empty() ? std::string("nothing (no package_path in the scene, ROS_PACKAGE_PATH unset)") : fmt::format("{}", fmt::join(searched, ", "))),
                            fmt::format("a folder '{}' in a directory of the scene's world.package_path or of ROS_PACKAGE_PATH", core::echo(package, 80)));
}

shape mesh_cache::mesh_shape(const std::string& file, const Eigen::Vector3d& scale, const core::source_loc& loc) {
    auto& cached = meshes_[fmt::format("{}|{}|{}|{}", file, scale.x(), scale.y(), scale.z())];
    if (!cached) cached = load_mesh(file, scale, loc);
    shape s;
    s.kind = shape_kind::mesh;
    s.mesh = cached;
    const Eigen::Vector3f lo = cached->positions.empty() ? Eigen::Vector3f::Zero() : cached->positions.front();
    Eigen::Vector3f mn = lo, mx = lo;
    for (const auto& v : cached->positions) mn = mn.cwiseMin(v), mx = mx.cwiseMax(v);
    s.size = (mx - mn).cast<double>();
    return s;
}

void check_joint(joint_model& j, const core::source_loc& at, const std::string& file) {
    const auto fail = [&](const std::string& what, const std::string& expected) { throw core::input_error(at, fmt::format("{}: joint '{}': {}", file, j.name, what), expected); };
    if (!j.actuated()) return;
    if (j.axis.norm() < 1e-9) fail("zero axis", "a non-zero <axis xyz>");
    j.axis.normalize();
    if (j.effort <= 0 || j.velocity <= 0) fail("effort and velocity limits must be positive", "<limit effort=\"…\" velocity=\"…\"> with positive values");
    if ((j.kind == joint_kind::revolute || j.kind == joint_kind::prismatic) && !(j.lower < j.upper))
        fail(fmt::format("lower limit {} is not below upper {}", j.lower, j.upper), "lower < upper");
}

void require_finite(const robot_model& r, const core::source_loc& at) {
    const std::string expected = "finite numbers of a sensible size";
    const auto fail = [&](const std::string& what) { throw core::input_error(at, fmt::format("{}: {}", r.file, what), expected); };
    const auto finite_shapes = [](const std::vector<shape>& shapes) {
        for (const auto& s : shapes) {
            if (!s.size.allFinite() || !s.origin.matrix().allFinite()) return false;
            if (s.mesh)
                for (const auto& p : s.mesh->positions)
                    if (!p.allFinite()) return false;
        }
        return true;
    };
    for (const auto& l : r.links) {
        if (!std::isfinite(l.mass)) fail(fmt::format("link '{}': mass {} is not finite", l.name, l.mass));
        if (!l.inertia.allFinite() || !l.inertial.matrix().allFinite()) fail(fmt::format("link '{}': <inertia> or the <inertial> origin is not finite", l.name));
        if (!finite_shapes(l.visuals) || !finite_shapes(l.collisions))
            fail(fmt::format("link '{}': a <visual> or <collision> origin, size or mesh scale is not finite", l.name));
    }
    for (const auto& j : r.joints) {
        if (!j.origin.matrix().allFinite() || !j.axis.allFinite()) fail(fmt::format("joint '{}': <origin> or <axis> is not finite", j.name));
        for (const double x : {j.lower, j.upper, j.effort, j.velocity})
            if (!std::isfinite(x)) fail(fmt::format("joint '{}': <limit> {} is not finite", j.name, x));
    }
}

}  // namespace neuroloop::world
