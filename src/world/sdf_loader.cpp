// SDF (libsdformat) → robot_model, the same description a URDF gives, so bodies, controllers and
// sensors are built alike. libsdformat resolves SDF's frames (poses relative_to any frame, axes
// expressed_in one); here every link is placed in its parent link's frame and every axis in the
// child link's, as URDF has them; a joint may sit anywhere in its child (its anchor). Nested
// models are flattened into scoped names (`inner::link`), as Gazebo names them; a joint to
// `world` hangs the robot from a static "world" link, as a URDF does. Warnings are errors: an
// element libsdformat does not know would otherwise be dropped with a line on the console.
#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <filesystem>
#include <regex>

#include <fmt/format.h>
#include <sdf/sdf.hh>
#include <tinyxml.h>

#include "neuroloop/core/input_file.hpp"

#include "model_files.hpp"

namespace neuroloop::world {

namespace {

transform to_transform(const ignition::math::Pose3d& p) {
    transform t = transform::Identity();
    t.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
    const auto& q = p.Rot();
    t.linear() = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
    return t;
}

// a link of the model or of a nested one, under its scoped name, placed in the top model's frame
struct flat_link {
    const sdf::Link* link;
    std::string name;
    transform in_model;
};

const flat_link* find_link(const std::vector<flat_link>& links, const std::string& name) {
    const auto l = std::find_if(links.begin(), links.end(), [&](const flat_link& f) { return f.name == name; });
    return l == links.end() ? nullptr : &*l;
}

// a link's pose in the top model's frame; "world" is the model's frame itself
transform pose_in_model(const std::vector<flat_link>& links, const std::string& name) {
    const flat_link* l = find_link(links, name);
    return l ? l->in_model : transform::Identity();
}

struct flat_joint {
    const sdf::Joint* joint;
    std::string name, parent, child;  ///< scoped; parent may be "world"
};

// Gazebo's stock materials, which models name by <script><name> alone
std::optional<std::array<float, 4>> gazebo_material(const std::string& name) {
    static const std::map<std::string, std::array<float, 4>> colours = {
        {"Gazebo/White", {1, 1, 1, 1}},          {"Gazebo/Grey", {0.7f, 0.7f, 0.7f, 1}},     {"Gazebo/Gray", {0.7f, 0.7f, 0.7f, 1}},
        {"Gazebo/DarkGrey", {0.35f, 0.35f, 0.35f, 1}}, {"Gazebo/DarkGray", {0.35f, 0.35f, 0.35f, 1}}, {"Gazebo/Black", {0.05f, 0.05f, 0.05f, 1}},
        {"Gazebo/FlatBlack", {0.1f, 0.1f, 0.1f, 1}}, {"Gazebo/Red", {1, 0, 0, 1}},             {"Gazebo/RedBright", {0.87f, 0.26f, 0.07f, 1}},
        {"Gazebo/Green", {0, 1, 0, 1}},          {"Gazebo/Blue", {0, 0, 1, 1}},              {"Gazebo/SkyBlue", {0.53f, 0.81f, 0.92f, 1}},
        {"Gazebo/Yellow", {1, 1, 0, 1}},         {"Gazebo/Orange", {1, 0.5f, 0.09f, 1}},     {"Gazebo/Purple", {1, 0, 1, 1}},
        {"Gazebo/Turquoise", {0, 1, 1, 1}},      {"Gazebo/Gold", {0.8f, 0.65f, 0.2f, 1}},    {"Gazebo/Wood", {0.55f, 0.4f, 0.25f, 1}},
        {"Gazebo/WoodFloor", {0.55f, 0.4f, 0.25f, 1}}, {"Gazebo/Bricks", {0.6f, 0.3f, 0.2f, 1}}, {"Gazebo/ZincYellow", {0.9f, 0.85f, 0.2f, 1}},
    };
    const auto c = colours.find(name);
    if (c == colours.end()) return std::nullopt;
    return c->second;
}

struct sdf_reader {
    std::string file, text;
    core::source_loc at;
    uri_resolver uris;
    mesh_cache meshes;

    // line `line` of this file, at its first character that is not a blank
    core::source_loc place(const std::string& in_file, int line) const {
        if (line <= 0) return {in_file};
        std::error_code ec;
        if (!std::filesystem::equivalent(in_file, file, ec)) return {in_file, line, 1};
        std::size_t pos = 0;
        for (int l = 1; l < line && pos != std::string::npos; ++l) pos = text.find('\n', pos) + 1;
        const auto first = pos == std::string::npos ? std::string::npos : text.find_first_not_of(" \t", pos);
        return {file, line, first == std::string::npos ? 1 : static_cast<int>(first - pos) + 1};
    }

    core::source_loc place_of(const sdf::ElementPtr& e) const {
        if (!e) return {file};
        return place(e->FilePath().empty() ? file : e->FilePath(), e->LineNumber().value_or(0));
    }

    [[noreturn]] void fail(const sdf::ElementPtr& e, const std::string& what, const std::string& expected) const {
        throw core::input_error(place_of(e), what, expected);
    }

    // an error's place: its line, or for errors that carry none (a name used twice, an invalid
    // inertia) the element it names, in brackets or after "named"
    core::source_loc locate(const sdf::Error& e) const {
        const std::string message = e.Message();
        core::source_loc where = place(e.FilePath().value_or(file), e.LineNumber().value_or(0));
        static const std::regex named(R"(\[([^\]]+)\]|named ([^\s.]+))");
        for (auto it = std::sregex_iterator(message.begin(), message.end(), named); it != std::sregex_iterator() && where.line == 0; ++it)
            if (const auto pos = text.find(fmt::format("name=\"{}\"", (*it)[1].matched ? (*it)[1].str() : (*it)[2].str())); pos != std::string::npos)
                where = place(file, static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) + 1);
        return where;
    }

    [[noreturn]] void rejected(const sdf::Errors& errors) const {
        const core::source_loc where = locate(errors.front());
        // libsdformat says only "Unable to read file" of XML that is not well-formed: where, tinyxml says
        if (TiXmlDocument xml; where.line == 0 && (xml.Parse(text.c_str()), xml.Error()))
            throw core::input_error({file, std::max(1, xml.ErrorRow()), std::max(1, xml.ErrorCol())}, fmt::format("not well-formed XML: {}", xml.ErrorDesc()),
                                    "a well-formed SDF file");
        throw core::input_error(where, fmt::format("not a valid SDF model: {}", core::echo(errors.front().Message(), 240)),
                                "an SDF file libsdformat accepts, with one <model>");
    }

    // What Gazebo loads despite libsdformat's complaint, a warning here as there: an inertia that
    // breaks the triangle inequality (ODE checks only that it is positive definite), a <script>
    // material without a <uri> (a stock material, drawn in its colour). The rest are errors.
    sdf::Errors tolerate(const sdf::Errors& errors) const {
        sdf::Errors fatal;
        for (const auto& e : errors) {
            const std::string m = e.Message();
            if (e.Code() == sdf::ErrorCode::LINK_INERTIA_INVALID || m.find("<script> element is missing a child <uri>") != std::string::npos)
                fmt::print(stderr, "neuroloop: warning: {}: {}\n", locate(e).str(), m);
            else
                fatal.push_back(e);
        }
        return fatal;
    }

    shape read_geometry(const sdf::Geometry& g, const std::string& where) {
        shape s;
        switch (g.Type()) {
            case sdf::GeometryType::BOX: {
                const auto d = g.BoxShape()->Size();
                s.kind = shape_kind::box;
                s.size = {d.X(), d.Y(), d.Z()};
                break;
            }
            case sdf::GeometryType::CYLINDER:
                s.kind = shape_kind::cylinder;
                s.size = {g.CylinderShape()->Radius(), g.CylinderShape()->Length(), 0};
                break;
            case sdf::GeometryType::SPHERE:
                s.kind = shape_kind::sphere;
                s.size = {g.SphereShape()->Radius(), 0, 0};
                break;
            case sdf::GeometryType::MESH: {
                const sdf::Mesh& m = *g.MeshShape();
                const auto uri = m.Element() ? m.Element()->FindElement("uri") : nullptr;
                const core::source_loc loc = place_of(uri ? uri : m.Element());
                const std::string from = m.FilePath().empty() ? file : m.FilePath();
                s = meshes.mesh_shape(uris.resolve(m.Uri(), from, loc), {m.Scale().X(), m.Scale().Y(), m.Scale().Z()}, loc);
                break;
            }
            default:
                fail(g.Element(), fmt::format("{}: unsupported geometry", where), "box, cylinder, sphere or mesh");
        }
        return s;
    }

    link_model read_link(const sdf::Link& l, const std::string& scoped_name) {
        link_model out;
        out.name = scoped_name;
        const auto& inertial = l.Inertial();
        out.mass = inertial.MassMatrix().Mass();
        if (out.mass < 0) fail(l.Element(), fmt::format("link '{}': negative mass {}", scoped_name, out.mass), "<mass> of at least 0");
        out.inertial = to_transform(inertial.Pose());
        const auto moi = inertial.MassMatrix().Moi();  // about the centre of mass, in the inertial frame
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) out.inertia(r, c) = moi(r, c);
        // a visual's or collision's geometry, placed in the link's frame
        const auto placed = [&](const auto& element, const char* what) {
            shape s = read_geometry(*element.Geom(), fmt::format("link '{}' {}", l.Name(), what));
            ignition::math::Pose3d pose;
            if (const auto e = element.SemanticPose().Resolve(pose, l.Name()); !e.empty()) rejected(e);
            s.origin = to_transform(pose);
            return s;
        };
        for (uint64_t k = 0; k < l.VisualCount(); ++k) {
            const sdf::Visual& v = *l.VisualByIndex(k);
            shape s = placed(v, "visual");
            // a <diffuse> colour, else the colour of a stock Gazebo material named in <script>,
            // else the mesh's own
            const sdf::Material* m = v.Material();
            const bool diffuse = m && m->Element() && m->Element()->HasElement("diffuse");
            if (diffuse) {
                const auto c = m->Diffuse();
                s.rgba = {c.R(), c.G(), c.B(), c.A()};
            } else if (const auto stock = m ? gazebo_material(m->ScriptName()) : std::nullopt) {
                s.rgba = *stock;
            } else if (s.mesh && s.mesh->rgba) {
                s.rgba = *s.mesh->rgba;
            }
            out.visuals.push_back(s);
        }
        for (uint64_t k = 0; k < l.CollisionCount(); ++k) out.collisions.push_back(placed(*l.CollisionByIndex(k), "collision"));
        return out;
    }

    joint_model read_joint(const flat_joint& fj, const std::vector<flat_link>& links, const robot_model& r) {
        const sdf::Joint& j = *fj.joint;
        joint_model out;
        out.name = fj.name;
        out.loc = place_of(j.Element());
        const auto refused = [&](const std::string& why) {
            return core::input_error(out.loc, fmt::format("joint '{}': {}", fj.name, why), "revolute, continuous, prismatic, fixed, ball, universal or revolute2");
        };
        switch (j.Type()) {
            case sdf::JointType::REVOLUTE: out.kind = joint_kind::revolute; break;
            case sdf::JointType::CONTINUOUS: out.kind = joint_kind::continuous; break;
            case sdf::JointType::PRISMATIC: out.kind = joint_kind::prismatic; break;
            case sdf::JointType::FIXED: out.kind = joint_kind::fixed; break;
            case sdf::JointType::BALL: out.kind = joint_kind::ball; break;
            case sdf::JointType::UNIVERSAL: out.kind = joint_kind::universal; break;
            case sdf::JointType::REVOLUTE2: out.kind = joint_kind::revolute2; break;
            case sdf::JointType::SCREW: throw refused("ODE has no screw joint (a rotation coupled to a slide by its thread pitch)");
            case sdf::JointType::GEARBOX: throw refused("ODE has no gearbox joint (two hinges coupled through a reference body)");
            default: throw refused("its type is not known");
        }
        out.parent = r.link_index(fj.parent);
        out.child = r.link_index(fj.child);
        out.origin = pose_in_model(links, fj.parent).inverse() * pose_in_model(links, fj.child);
        // the joint's place in its child link: the hinge's point, wherever the file puts it
        const std::string child_in_scope = j.ChildLinkName();
        ignition::math::Pose3d in_child;
        if (const auto e = j.SemanticPose().Resolve(in_child, child_in_scope); !e.empty()) rejected(e);
        out.anchor = {in_child.Pos().X(), in_child.Pos().Y(), in_child.Pos().Z()};
        const auto axis = [&](unsigned k, Eigen::Vector3d& xyz) {
            const sdf::JointAxis* a = j.Axis(k);
            if (!a) return a;
            ignition::math::Vector3d v;
            if (const auto e = a->ResolveXyz(v, child_in_scope); !e.empty()) rejected(e);
            xyz = {v.X(), v.Y(), v.Z()};
            return a;
        };
        if (const sdf::JointAxis* a = axis(0, out.axis)) {
            // SDF's defaults mean "no limit": ±1e16 for positions, -1 (or inf) for effort and velocity
            if (out.kind == joint_kind::revolute || out.kind == joint_kind::prismatic) {
                if (a->Lower() > -1e16) out.lower = a->Lower();
                if (a->Upper() < 1e16) out.upper = a->Upper();
            }
            if (a->Effort() >= 0 && std::isfinite(a->Effort())) out.effort = a->Effort();
            if (a->MaxVelocity() >= 0 && std::isfinite(a->MaxVelocity())) out.velocity = a->MaxVelocity();
            out.damping = a->Damping(), out.friction = a->Friction();
        }
        axis(1, out.axis2);
        check_joint(out);
        return out;
    }

    // the links and joints of `m` and of the models nested in it, scoped as `prefix…`, with
    // every link placed in the top model's frame (`m` is at `model_in_top` in it)
    void flatten(const sdf::Model& m, const std::string& prefix, const transform& model_in_top, std::vector<flat_link>& links, std::vector<flat_joint>& joints) {
        for (uint64_t k = 0; k < m.LinkCount(); ++k) {
            const sdf::Link* l = m.LinkByIndex(k);
            ignition::math::Pose3d pose;
            if (const auto e = l->SemanticPose().Resolve(pose); !e.empty()) rejected(e);
            links.push_back({l, prefix + l->Name(), model_in_top * to_transform(pose)});
        }
        for (uint64_t k = 0; k < m.JointCount(); ++k) {
            const sdf::Joint* j = m.JointByIndex(k);
            std::string parent, child;
            if (const auto e = j->ResolveParentLink(parent); !e.empty()) rejected(e);
            if (const auto e = j->ResolveChildLink(child); !e.empty()) rejected(e);
            joints.push_back({j, prefix + j->Name(), parent == "world" ? parent : prefix + parent, prefix + child});
        }
        for (uint64_t k = 0; k < m.ModelCount(); ++k) {
            const sdf::Model* nested = m.ModelByIndex(k);
            ignition::math::Pose3d pose;
            if (const auto e = nested->SemanticPose().Resolve(pose); !e.empty()) rejected(e);
            flatten(*nested, prefix + nested->Name() + "::", model_in_top * to_transform(pose), links, joints);
        }
    }
};

}  // namespace

robot_model load_sdf(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& search_path) {
    sdf_reader rd{file, core::read_input_file(file, referenced_at, "SDF file"), referenced_at, uri_resolver(search_path), {}};
    sdf::ParserConfig config;
    config.SetWarningsPolicy(sdf::EnforcementPolicy::ERR);
    config.SetUnrecognizedElementsPolicy(sdf::EnforcementPolicy::ERR);
    // <include><uri>model://…</uri> found as meshes are; "" tells libsdformat it was not
    config.SetFindCallback([&](const std::string& uri) { return rd.uris.find(uri, file).value_or(""); });
    sdf::Root root;
    sdf::Console::Instance()->SetQuiet(true);  // its errors come back to us, to be placed in the file
    if (const sdf::Errors errors = rd.tolerate(root.Load(file, config)); !errors.empty()) rd.rejected(errors);
    const sdf::Model* model = root.Model();
    if (!model) throw core::input_error({file}, "no <model> in the SDF file", "an SDF file with one <model> (a <world> is a scene's business)");
    robot_model r;
    r.name = model->Name();
    r.file = file;
    std::vector<flat_link> links;
    std::vector<flat_joint> joints;
    rd.flatten(*model, "", transform::Identity(), links, joints);
    const auto link_named = [&](const std::string& name) { return find_link(links, name); };
    // the root: "world" where a joint holds the model to it (a static link at the model's frame,
    // as in a URDF), else the first link no joint has as its child; every other link that is no
    // joint's child floats free of it, as in Gazebo
    const bool to_world = std::any_of(joints.begin(), joints.end(), [](const flat_joint& j) { return j.parent == "world"; });
    std::vector<std::string> roots;
    if (to_world) roots.push_back("world");
    for (const auto& l : links)
        if (std::none_of(joints.begin(), joints.end(), [&](const flat_joint& j) { return j.child == l.name; })) roots.push_back(l.name);
    if (roots.empty()) rd.fail(model->Element(), fmt::format("model '{}': every link is some joint's child, none is the root", model->Name()), "a link that is no joint's child");
    if (to_world) r.links.push_back({"world", 0, transform::Identity(), Eigen::Matrix3d::Zero(), {}, {}});
    std::deque<std::string> todo;
    const auto visit = [&](const std::string& name) {
        if (name != "world") r.links.push_back(rd.read_link(*link_named(name)->link, name));
        todo.push_back(name);
    };
    visit(roots.front());
    if (!to_world) r.root_in_model = link_named(roots.front())->in_model;
    // links and joints breadth-first from the root, so parents are built first, as from a URDF
    std::vector<const flat_joint*> order, loops;
    const auto descend = [&] {
        while (!todo.empty()) {
            const std::string l = todo.front();
            todo.pop_front();
            for (const auto& j : joints)
                if (j.parent == l) {
                    // a second way to a link closes a kinematic loop: its joint joins two bodies
                    // placed already, as ODE and Gazebo allow
                    if (r.link_index(j.child) >= 0) {
                        loops.push_back(&j);
                        continue;
                    }
                    order.push_back(&j);
                    visit(j.child);
                }
        }
    };
    descend();
    for (std::size_t k = 1; k < roots.size(); ++k) {
        visit(roots[k]);
        descend();
    }
    // a free link hangs from the root by a floating joint, which builds no constraint
    for (std::size_t k = 0; k < r.links.size(); ++k) {
        const std::string& name = r.links[k].name;
        const auto incoming = std::find_if(order.begin(), order.end(), [&](const flat_joint* j) { return j->child == name; });
        if (incoming != order.end()) {
            r.joints.push_back(rd.read_joint(**incoming, links, r));
        } else if (k != 0) {
            joint_model free;
            free.name = name + "::free";
            free.kind = joint_kind::floating;
            free.parent = 0, free.child = static_cast<int>(k);
            free.origin = r.root_in_model.inverse() * link_named(name)->in_model;
            free.loc = rd.place_of(link_named(name)->link->Element());
            r.joints.push_back(free);
        }
    }
    for (const flat_joint* j : loops) {
        r.joints.push_back(rd.read_joint(*j, links, r));
        r.joints.back().closes_loop = true;
    }
    if (r.links.size() != links.size() + (to_world ? 1 : 0)) rd.fail(model->Element(), "links that joints do not connect", "a tree of links");
    require_finite(r, referenced_at);
    return r;
}

}  // namespace neuroloop::world
