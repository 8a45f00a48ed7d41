// URDF (urdfdom) → robot_model. urdfdom reports parse errors only through its console, so a
// file it rejects is reported with the reason it printed when that can be recovered, and every
// semantic problem (a floating joint, a mesh that does not load) names the URDF and the element.
#include <deque>
#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include "neuroloop/world/robot_model.hpp"

namespace neuroloop::world {

namespace {

transform to_transform(const urdf::Pose& p) {
    transform t = transform::Identity();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
    return t;
}

struct loader {
    std::string file;
    core::source_loc at;
    std::map<std::string, std::shared_ptr<const triangle_mesh>> meshes;

    [[noreturn]] void fail(const std::string& what, const std::string& expected = {}) const {
        throw core::input_error(at, fmt::format("{}: {}", file, what), expected);
    }

    std::string mesh_path(const std::string& name) const {
        std::string p = name;
        if (p.rfind("file://", 0) == 0) p = p.substr(7);
        if (p.rfind("package://", 0) == 0)
            fail(fmt::format("mesh '{}' uses a ROS package path", name), "a path relative to the URDF file");
        const std::filesystem::path path(p);
        return path.is_absolute() ? p : (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
    }

    bool read_geometry(const urdf::GeometrySharedPtr& g, shape& s, const std::string& where) {
        if (!g) return false;
        switch (g->type) {
            case urdf::Geometry::BOX: {
                const auto& d = static_cast<const urdf::Box&>(*g).dim;
                s.kind = shape_kind::box;
                s.size = {d.x, d.y, d.z};
                break;
            }
            case urdf::Geometry::CYLINDER: {
                const auto& c = static_cast<const urdf::Cylinder&>(*g);
                s.kind = shape_kind::cylinder;
                s.size = {c.radius, c.length, 0};
                break;
            }
            case urdf::Geometry::SPHERE:
                s.kind = shape_kind::sphere;
                s.size = {static_cast<const urdf::Sphere&>(*g).radius, 0, 0};
                break;
            case urdf::Geometry::MESH: {
                const auto& m = static_cast<const urdf::Mesh&>(*g);
                const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
                const std::string path = mesh_path(m.filename);
                const std::string key = fmt::format("{}|{}|{}|{}", path, scale.x(), scale.y(), scale.z());
                auto& cached = meshes[key];
                if (!cached) cached = load_mesh(path, scale, core::source_loc{file});
                s.kind = shape_kind::mesh;
                s.mesh = cached;
                const Eigen::Vector3f lo = cached->positions.empty() ? Eigen::Vector3f::Zero() : cached->positions.front();
                Eigen::Vector3f mn = lo, mx = lo;
                for (const auto& v : cached->positions) mn = mn.cwiseMin(v), mx = mx.cwiseMax(v);
                s.size = (mx - mn).cast<double>();
                break;
            }
            default:
                fail(fmt::format("{}: unsupported geometry", where), "box, cylinder, sphere or mesh");
        }
        return true;
    }

    link_model read_link(const urdf::Link& l) {
        link_model out;
        out.name = l.name;
        if (l.inertial) {
            out.mass = l.inertial->mass;
            out.inertial = to_transform(l.inertial->origin);
            const auto& i = *l.inertial;
            out.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
            if (out.mass < 0) fail(fmt::format("link '{}': negative mass {}", l.name, out.mass), "mass >= 0");
        }
        for (const auto& v : l.visual_array) {
            shape s;
            if (!read_geometry(v->geometry, s, fmt::format("link '{}' visual", l.name))) continue;
            s.origin = to_transform(v->origin);
            if (v->material) s.rgba = {v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a};
            out.visuals.push_back(s);
        }
        for (const auto& c : l.collision_array) {
            shape s;
            if (!read_geometry(c->geometry, s, fmt::format("link '{}' collision", l.name))) continue;
            s.origin = to_transform(c->origin);
            out.collisions.push_back(s);
        }
        return out;
    }

    joint_model read_joint(const urdf::Joint& j, const robot_model& r) {
        joint_model out;
        out.name = j.name;
        switch (j.type) {
            case urdf::Joint::REVOLUTE: out.kind = joint_kind::revolute; break;
            case urdf::Joint::CONTINUOUS: out.kind = joint_kind::continuous; break;
            case urdf::Joint::PRISMATIC: out.kind = joint_kind::prismatic; break;
            case urdf::Joint::FIXED: out.kind = joint_kind::fixed; break;
            default: fail(fmt::format("joint '{}': floating and planar joints are not supported", j.name), "revolute, continuous, prismatic or fixed");
        }
        out.parent = r.link_index(j.parent_link_name);
        out.child = r.link_index(j.child_link_name);
        out.origin = to_transform(j.parent_to_joint_origin_transform);
        out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
        if (out.actuated() && out.axis.norm() < 1e-9) fail(fmt::format("joint '{}': zero axis", j.name), "a non-zero <axis xyz>");
        if (out.actuated()) out.axis.normalize();
        if (j.limits) {
            out.lower = j.limits->lower;
            out.upper = j.limits->upper;
            out.effort = j.limits->effort;
            out.velocity = j.limits->velocity;
        }
        if (out.actuated() && (out.effort <= 0 || out.velocity <= 0))
            fail(fmt::format("joint '{}': effort and velocity limits must be positive", j.name), "<limit effort=\"…\" velocity=\"…\"> with positive values");
        if ((out.kind == joint_kind::revolute || out.kind == joint_kind::prismatic) && !(out.lower < out.upper))
            fail(fmt::format("joint '{}': lower limit {} is not below upper {}", j.name, out.lower, out.upper), "lower < upper");
        return out;
    }
};

}  // namespace

int robot_model::link_index(const std::string& n) const {
    for (std::size_t i = 0; i < links.size(); ++i)
        if (links[i].name == n) return static_cast<int>(i);
    return -1;
}

int robot_model::joint_index(const std::string& n) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == n) return static_cast<int>(i);
    return -1;
}

robot_model load_urdf(const std::string& file, const core::source_loc& referenced_at) {
    loader ld{file, referenced_at, {}};
    if (!std::filesystem::exists(file)) ld.fail("URDF file not found", "a path, relative to the scenario, of an existing .urdf file");
    const urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(file);
    if (!m) ld.fail("not a valid URDF (urdfdom rejected it; its message is above)", "a URDF that check_urdf accepts");
    robot_model r;
    r.name = m->getName();
    r.file = file;
    // links and joints in breadth-first order from the root, so parents are built first
    std::deque<urdf::LinkConstSharedPtr> todo{m->getRoot()};
    while (!todo.empty()) {
        const auto l = todo.front();
        todo.pop_front();
        r.links.push_back(ld.read_link(*l));
        for (const auto& c : l->child_links) todo.push_back(c);
    }
    r.root = 0;
    todo.push_back(m->getRoot());
    while (!todo.empty()) {
        const auto l = todo.front();
        todo.pop_front();
        for (const auto& j : l->child_joints) r.joints.push_back(ld.read_joint(*j, r));
        for (const auto& c : l->child_links) todo.push_back(c);
    }
    return r;
}

}  // namespace neuroloop::world
