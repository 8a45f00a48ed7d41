// URDF (urdfdom) → robot_model. urdfdom reports parse errors only through its console, so a
// file it rejects is reported with the reason it printed when that can be recovered, and every
// semantic problem (a floating joint, a mesh that does not load) names the URDF and the element.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <filesystem>
#include <regex>
#include <sstream>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "neuroloop/core/input_file.hpp"

#include "model_files.hpp"

namespace neuroloop::world {

namespace {

transform to_transform(const urdf::Pose& p) {
    transform t = transform::Identity();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
    return t;
}

// urdfdom says why it rejects a file only through console_bridge, which prints urdfdom's own
// source file and line: the first error is kept for our message, warnings name the URDF instead
struct urdfdom_messages final : console_bridge::OutputHandler {
    std::string file, first_error;
    explicit urdfdom_messages(std::string f) : file(std::move(f)) { console_bridge::useOutputHandler(this); }
    ~urdfdom_messages() override { console_bridge::restorePreviousOutputHandler(); }
    urdfdom_messages(const urdfdom_messages&) = delete;
    urdfdom_messages& operator=(const urdfdom_messages&) = delete;
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
            if (first_error.empty()) first_error = text;
        } else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
            fmt::print(stderr, "neuroloop: warning: {}: {}\n", file, text);
        }
    }
};

struct loader {
    std::string file;
    core::source_loc at;
    uri_resolver uris;
    mesh_cache meshes;
    std::string_view text;  ///< the URDF's text, to give places in it

    // file:line:col of the first occurrence of `needle` in the URDF, or the file alone
    core::source_loc place_of(const std::string& needle) const {
        const auto pos = text.find(needle);
        if (pos == std::string_view::npos) return {file};
        const auto line_start = text.rfind('\n', pos);
        const auto col = line_start == std::string_view::npos ? pos + 1 : pos - line_start;
        return {file, static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) + 1, static_cast<int>(col)};
    }

    // urdfdom's reason, placed at the element it names ("joint [j] ...") or at the value it quotes
    // ("length [1+1] is not a valid float"); a file with no <robot> at its first element
    [[noreturn]] void rejected(const std::string& why, const TiXmlDocument& xml) const {
        core::source_loc where{file};
        static const std::regex quoted(R"(\[([^\]]+)\]|\(([^)]+)\))");  // urdfdom quotes in [] or ()
        for (const char* form : {"name=\"{}\"", "\"{}\"", "'{}'"})  // an element it names first, then a value
            for (auto it = std::sregex_iterator(why.begin(), why.end(), quoted); it != std::sregex_iterator() && where.line == 0; ++it)
                where = place_of(fmt::format(fmt::runtime(form), (*it)[1].matched ? (*it)[1].str() : (*it)[2].str()));
        if (where.line == 0 && why.find("'robot' element") != std::string::npos)
            where = xml.RootElement() ? core::source_loc{file, xml.RootElement()->Row(), xml.RootElement()->Column()} : core::source_loc{file, 1, 1};
        throw core::input_error(where, "not a valid URDF: " + (why.empty() ? std::string("urdfdom rejected it") : core::echo(why, 240)),
                                "a URDF that check_urdf accepts");
    }

    [[noreturn]] void fail(const std::string& what, const std::string& expected = {}) const {
        throw core::input_error(at, fmt::format("{}: {}", file, what), expected);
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
                const core::source_loc at = place_of(m.filename);
                s = meshes.mesh_shape(uris.resolve(m.filename, file, at), {m.scale.x, m.scale.y, m.scale.z}, at);
                break;
            }
            default:
                fail(fmt::format("{}: unsupported geometry", where), "box, cylinder, sphere or mesh");
        }
        return true;
    }

    // urdfdom refuses "nan" in most places but only logs it in an <inertial>, <visual> or
    // <collision>, which it then drops (a link silently massless): every number of the file must
    // be finite before it is parsed, and the message names the URDF's line and element
    void require_finite_numbers(const std::string& text) const {
        static const std::regex numeric(R"re(\b(value|ixx|ixy|ixz|iyy|iyz|izz|xyz|rpy|size|scale|radius|length|lower|upper|effort|velocity)\s*=\s*"([^"]*)")re");
        static const std::regex opened(R"re(<(link|joint)\s[^>]*?name\s*=\s*"([^"]*)")re");
        static const std::regex tag(R"re(<(\w+)[^<]*$)re");
        for (auto it = std::sregex_iterator(text.begin(), text.end(), numeric); it != std::sregex_iterator(); ++it) {
            std::istringstream tokens((*it)[2].str());
            for (std::string token; tokens >> token;) {
                double x = 0;
                const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), x);
                if (end != token.data() + token.size()) continue;  // not a number: urdfdom refuses it itself
                if (error == std::errc() && std::isfinite(x)) continue;
                // where: the line, the element, and the link or joint opened last before it
                const auto before = text.begin() + it->position(0);
                std::string owner;
                for (auto o = std::sregex_iterator(text.begin(), before, opened); o != std::sregex_iterator(); ++o)
                    owner = fmt::format("{} '{}': ", (*o)[1].str(), (*o)[2].str());
                std::smatch element;
                std::regex_search(text.cbegin(), before, element, tag);
                fail(fmt::format("line {}: {}<{} {}=\"{}\"> is not finite", std::count(text.begin(), before, '\n') + 1, owner, element[1].str(), (*it)[1].str(), token),
                     "finite numbers (no nan or inf)");
            }
        }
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
            // urdfdom gives a <material> with a texture and no <color> black: the mesh's own colour is nearer
            const auto* mat = v->material.get();
            const bool textured_only = mat && !mat->texture_filename.empty() && mat->color.r == 0 && mat->color.g == 0 && mat->color.b == 0;
            if (mat && !textured_only)
                s.rgba = {mat->color.r, mat->color.g, mat->color.b, mat->color.a};
            else if (s.mesh && s.mesh->rgba)
                s.rgba = *s.mesh->rgba;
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

    // file:line:col of the <joint> element named `name` (scanned by hand: std::regex recurses
    // per character, and a long tag would overflow the stack)
    core::source_loc joint_place(const std::string& name) const {
        const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
        const auto names = [&](std::string_view tag) {
            for (auto found = tag.find("name"); found != std::string_view::npos; found = tag.find("name", found + 1)) {
                if (found == 0 || !blank(tag[found - 1])) continue;
                auto k = found + 4;
                while (k < tag.size() && blank(tag[k])) ++k;
                if (k >= tag.size() || tag[k++] != '=') continue;
                while (k < tag.size() && blank(tag[k])) ++k;
                if (k >= tag.size() || (tag[k] != '"' && tag[k] != '\'')) continue;
                const char quote = tag[k++];
                if (tag.substr(k, name.size()) == name && k + name.size() < tag.size() && tag[k + name.size()] == quote) return true;
            }
            return false;
        };
        for (auto pos = text.find("<joint"); pos != std::string_view::npos; pos = text.find("<joint", pos + 1))
            if (names(text.substr(pos, text.find('>', pos) - pos))) {
                const auto line_start = text.rfind('\n', pos);
                return {file, static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) + 1,
                        static_cast<int>(line_start == std::string_view::npos ? pos + 1 : pos - line_start)};
            }
        return {file};
    }

    joint_model read_joint(const urdf::Joint& j, const robot_model& r) {
        joint_model out;
        out.name = j.name;
        out.loc = joint_place(j.name);
        switch (j.type) {
            case urdf::Joint::REVOLUTE: out.kind = joint_kind::revolute; break;
            case urdf::Joint::CONTINUOUS: out.kind = joint_kind::continuous; break;
            case urdf::Joint::PRISMATIC: out.kind = joint_kind::prismatic; break;
            case urdf::Joint::FIXED: out.kind = joint_kind::fixed; break;
            case urdf::Joint::FLOATING: out.kind = joint_kind::floating; break;
            default:
                throw core::input_error(out.loc, fmt::format("joint '{}': a planar joint cannot be built in ODE, whose plane joint holds a body to the world's x-y plane", j.name),
                                        "revolute, continuous, prismatic, fixed or floating");
        }
        out.parent = r.link_index(j.parent_link_name);
        out.child = r.link_index(j.child_link_name);
        out.origin = to_transform(j.parent_to_joint_origin_transform);
        out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
        // URDF: limits only for revolute and prismatic joints, effort and velocity optional for
        // continuous ones (urdfdom gives 0 where an attribute is missing, read as no limit)
        if (j.limits) {
            if (out.kind == joint_kind::revolute || out.kind == joint_kind::prismatic) out.lower = j.limits->lower, out.upper = j.limits->upper;
            if (j.limits->effort != 0) out.effort = j.limits->effort;
            if (j.limits->velocity != 0) out.velocity = j.limits->velocity;
        }
        if (j.dynamics) out.damping = j.dynamics->damping, out.friction = j.dynamics->friction;
        check_joint(out);
        return out;
    }

    // a <mimic> names a joint that may come later in the tree: resolved once all are read
    void read_mimics(const urdf::ModelInterface& m, robot_model& r) const {
        for (auto& out : r.joints) {
            const auto& j = *m.getJoint(out.name);
            if (!j.mimic) continue;
            const int leader = r.joint_index(j.mimic->joint_name);
            if (leader < 0 || !r.joints[static_cast<std::size_t>(leader)].actuated() || !out.actuated() || r.joints[static_cast<std::size_t>(leader)].mimic.leader >= 0)
                throw core::input_error(out.loc, fmt::format("joint '{}' mimics '{}', which is not a revolute, continuous or prismatic joint of its own", out.name, j.mimic->joint_name),
                                        "<mimic joint=\"…\"> naming a movable joint that mimics no other, on a movable joint");
            out.mimic = {leader, j.mimic->multiplier, j.mimic->offset};
        }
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

robot_model load_urdf(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& package_path) {
    loader ld{file, referenced_at, uri_resolver(package_path), {}, {}};
    const std::string text = core::read_input_file(file, referenced_at, "URDF file");
    ld.text = text;
    // urdfdom reports broken XML without its line: parse it first where the line is known
    TiXmlDocument xml;
    // an empty document's error is at no row: it is the file from its start
    if (xml.Parse(text.c_str()), xml.Error())
        throw core::input_error({file, std::max(1, xml.ErrorRow()), std::max(1, xml.ErrorCol())}, fmt::format("not well-formed XML: {}", xml.ErrorDesc()), "a well-formed URDF");
    ld.require_finite_numbers(text);
    if (text.find("<xacro:") != std::string::npos)
        throw core::input_error(ld.place_of("<xacro:"), "a xacro file (it uses xacro: elements), and Debian has no xacro processor",
                                "a URDF: expand it where ROS is installed (`xacro robot.urdf.xacro > robot.urdf`) and name the .urdf");
    urdfdom_messages messages(file);
    const urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(text);
    if (!m) ld.rejected(messages.first_error, xml);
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
    ld.read_mimics(*m, r);
    require_finite(r, referenced_at);
    return r;
}

}  // namespace neuroloop::world
