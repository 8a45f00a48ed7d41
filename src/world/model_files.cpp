// Robot model files: the format chosen by extension, URIs resolved as ROS and Gazebo resolve
// them, and the checks both formats share.
#include "model_files.hpp"

#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sdf/sdf.hh>
#include <tinyxml.h>

#include "neuroloop/core/input_file.hpp"

namespace neuroloop::world {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> env_path(const char* variable) {
    std::vector<std::string> out;
    if (const char* v = std::getenv(variable)) {
        std::istringstream dirs(v);
        for (std::string d; std::getline(dirs, d, ':');)
            if (!d.empty()) out.push_back(d);
    }
    return out;
}

// the <name> a package.xml declares, or "" where it has none
std::string package_name(const fs::path& package_xml) {
    std::ifstream in(package_xml);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    static const std::regex name(R"(<name>\s*([^<\s]+)\s*</name>)");
    std::smatch m;
    return std::regex_search(text, m, name) ? m[1].str() : std::string();
}

// ROS's crawl: a folder with a package.xml is a package and is not entered; others are, to a
// depth that covers a workspace's src/<group>/<repository>/<package>
void index_packages(const fs::path& dir, int depth, std::map<std::string, std::string>& out) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return;
    if (fs::exists(dir / "package.xml", ec)) {
        if (const auto n = package_name(dir / "package.xml"); !n.empty()) out.emplace(n, dir.lexically_normal().string());
        return;
    }
    if (depth == 0) return;
    for (const char* ignore : {"CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE"})
        if (fs::exists(dir / ignore, ec)) return;
    std::vector<fs::path> children;
    for (const auto& e : fs::directory_iterator(dir, fs::directory_options::skip_permission_denied, ec))
        if (e.is_directory(ec) && e.path().filename().string().front() != '.') children.push_back(e.path());
    std::sort(children.begin(), children.end());  // the first of two packages of one name, whatever the file system's order
    for (const auto& c : children) index_packages(c, depth - 1, out);
}

// "scheme://first/rest" → {first, rest}
std::pair<std::string, std::string> split_uri(const std::string& uri, std::size_t scheme_length) {
    const std::string rest = uri.substr(scheme_length);
    const auto slash = rest.find('/');
    return {rest.substr(0, slash), slash == std::string::npos ? "" : rest.substr(slash + 1)};
}

}  // namespace

uri_resolver::uri_resolver(std::vector<std::string> search_path) : package_roots_(search_path), model_roots_(std::move(search_path)) {
    for (const auto& d : env_path("ROS_PACKAGE_PATH")) package_roots_.push_back(d);
    for (const auto& d : env_path("AMENT_PREFIX_PATH")) package_roots_.push_back((fs::path(d) / "share").string());
    for (const char* v : {"GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH", "GAZEBO_MODEL_PATH", "SDF_PATH"})
        for (const auto& d : env_path(v)) model_roots_.push_back(d);
}

std::optional<std::string> uri_resolver::find(const std::string& uri, const std::string& model_file) {
    const auto inside = [](const fs::path& dir, const std::string& rest) { return (dir / rest).lexically_normal().string(); };
    const fs::path model_dir = fs::absolute(fs::path(model_file)).parent_path();
    std::error_code ec;
    if (uri.rfind("package://", 0) == 0) {
        const auto [name, rest] = split_uri(uri, 10);
        if (name.empty()) return std::nullopt;
        // the package the model file is in, then the search path by package.xml name, then by folder name
        for (fs::path d = model_dir; d.has_relative_path(); d = d.parent_path())
            if (fs::exists(d / "package.xml", ec) && package_name(d / "package.xml") == name) return inside(d, rest);
        if (!packages_) {
            packages_.emplace();
            for (const auto& root : package_roots_) index_packages(root, 5, *packages_);
        }
        if (const auto p = packages_->find(name); p != packages_->end()) return inside(p->second, rest);
        for (const auto& dir : package_roots_) {
            const fs::path d = fs::path(dir).lexically_normal();
            if (fs::is_directory(d / name, ec)) return inside(d / name, rest);
            if ((d.has_filename() ? d : d.parent_path()).filename() == name && fs::is_directory(d, ec)) return inside(d, rest);
        }
        return std::nullopt;
    }
    if (uri.rfind("model://", 0) == 0) {
        const auto [name, rest] = split_uri(uri, 8);
        if (name.empty()) return std::nullopt;
        for (const auto& dir : model_roots_)
            if (fs::is_directory(fs::path(dir) / name, ec)) return inside(fs::path(dir) / name, rest);
        // beside the file that names it (a scene beside its models); a model file inside its own
        // model folder names its meshes model://<that folder>/…
        if (fs::is_directory(model_dir / name, ec)) return inside(model_dir / name, rest);
        for (fs::path d = model_dir; d.has_relative_path(); d = d.parent_path())
            if (d.filename() == name) return inside(d, rest);
        return std::nullopt;
    }
    const std::string p = uri.rfind("file://", 0) == 0 ? uri.substr(7) : uri;
    return fs::path(p).is_absolute() ? fs::path(p).lexically_normal().string() : inside(fs::path(model_file).parent_path(), p);
}

std::string uri_resolver::resolve(const std::string& uri, const std::string& model_file, const core::source_loc& at) {
    if (auto found = find(uri, model_file)) return *found;
    const bool package = uri.rfind("package://", 0) == 0;
    const auto [name, rest] = split_uri(uri, package ? 10 : 8);
    const auto& roots = package ? package_roots_ : model_roots_;
    const std::string variables = package ? "ROS_PACKAGE_PATH, AMENT_PREFIX_PATH" : "GZ_SIM_RESOURCE_PATH, GAZEBO_MODEL_PATH, SDF_PATH";
    throw core::input_error(at,
                            fmt::format("'{}': {} '{}' not found; searched {}", core::echo(uri, 240), package ? "package" : "model", core::echo(name, 80),
                                        roots.empty() ? fmt::format("nothing (no package_path in the scene, {} unset)", variables) : fmt::format("{}", fmt::join(roots, ", "))),
                            package ? fmt::format("a package whose package.xml is named '{}' in a folder of the scene's world.package_path, {}", core::echo(name, 80), variables)
                                    : fmt::format("a folder '{}' in the scene's folder, its world.package_path or {}", core::echo(name, 80), variables));
}

std::string resolve_model_path(const std::string& uri, const std::string& model_file, const std::vector<std::string>& search_path, const core::source_loc& at) {
    return uri_resolver(search_path).resolve(uri, model_file, at);
}

namespace {

// "1.10" > "1.9"
std::pair<int, int> version_of(const std::string& v) {
    int major = 0, minor = 0;
    std::sscanf(v.c_str(), "%d.%d", &major, &minor);
    return {major, minor};
}

// a Gazebo model folder: the SDF its model.config lists for the newest version libsdformat reads
std::string model_folder_sdf(const fs::path& dir, const core::source_loc& at) {
    const fs::path config = dir / "model.config";
    const std::string text = core::read_input_file(config.string(), at, "Gazebo model.config");
    TiXmlDocument xml;
    xml.Parse(text.c_str());
    if (xml.Error()) throw core::input_error({config.string(), xml.ErrorRow(), xml.ErrorCol()}, fmt::format("not well-formed XML: {}", xml.ErrorDesc()), "a Gazebo model.config");
    const TiXmlElement* model = xml.FirstChildElement("model");
    const auto newest = version_of(sdf::SDF::Version());
    std::string chosen;
    std::pair<int, int> chosen_version{-1, -1};
    for (const TiXmlElement* e = model ? model->FirstChildElement("sdf") : nullptr; e; e = e->NextSiblingElement("sdf")) {
        const char* v = e->Attribute("version");
        const auto version = version_of(v ? v : "0.0");
        if (e->GetText() && version <= newest && version > chosen_version) chosen = e->GetText(), chosen_version = version;
    }
    if (chosen.empty())
        throw core::input_error({config.string(), model ? model->Row() : 1, model ? model->Column() : 1}, "no <sdf> file of a version libsdformat reads",
                                fmt::format("<model><sdf version=\"…\">file.sdf</sdf></model> with a version up to {}", sdf::SDF::Version()));
    return (dir / chosen).lexically_normal().string();
}

}  // namespace

robot_model load_robot_model(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& search_path) {
    const bool uri = file.find("://") != std::string::npos;
    std::string path = uri ? uri_resolver(search_path).resolve(file, referenced_at.file, referenced_at) : file;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        if (!fs::exists(fs::path(path) / "model.config", ec))
            throw core::input_error(referenced_at, fmt::format("robot file '{}' is a directory with no model.config", core::echo(path, 240)),
                                    "a URDF or SDF file, or a Gazebo model folder");
        path = model_folder_sdf(path, referenced_at);
    }
    const auto extension = fs::path(path).extension();
    if (extension == ".sdf") return load_sdf(path, referenced_at, search_path);
    if (extension == ".xacro")
        throw core::input_error(referenced_at, fmt::format("'{}' is a xacro file, and Debian has no xacro processor", core::echo(path, 240)),
                                "a URDF: expand it where ROS is installed (`xacro robot.urdf.xacro > robot.urdf`) and name the .urdf");
    // any other name is read as URDF, as every robot file was before SDF: its errors (not XML, a
    // missing file) say what a URDF file should be
    return load_urdf(path, referenced_at, search_path);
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

void check_joint(joint_model& j) {
    const auto fail = [&](const std::string& what, const std::string& expected) { throw core::input_error(j.loc, fmt::format("joint '{}': {}", j.name, what), expected); };
    if (j.kind == joint_kind::fixed || j.kind == joint_kind::floating) return;
    if (j.axis.norm() < 1e-9) fail("zero axis", "a non-zero <axis xyz>");
    j.axis.normalize();
    if (j.kind == joint_kind::universal || j.kind == joint_kind::revolute2) {
        if (j.axis2.norm() < 1e-9) fail("zero second axis", "a non-zero <axis2 xyz>");
        j.axis2.normalize();
        if (j.axis.cross(j.axis2).norm() < 1e-6) fail("its two axes are parallel", "<axis> and <axis2> in different directions");
    }
    if (j.effort < 0 || j.velocity < 0) fail(fmt::format("effort limit {} or velocity limit {} is negative", j.effort, j.velocity), "<limit effort=\"…\" velocity=\"…\"> of at least 0");
    if (j.lower > j.upper) fail(fmt::format("lower limit {} is above upper {}", j.lower, j.upper), "lower <= upper");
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
        // a limit the file does not give is infinite; one it gives as nan is not a number
        for (const double x : {j.lower, j.upper, j.effort, j.velocity, j.damping, j.friction})
            if (std::isnan(x)) fail(fmt::format("joint '{}': <limit> or <dynamics> {} is not a number", j.name, x));
        if (!j.anchor.allFinite() || !j.axis2.allFinite()) fail(fmt::format("joint '{}': its pose in the child link or <axis2> is not finite", j.name));
    }
}

}  // namespace neuroloop::world
