// SDF (libsdformat) → robot_model, the same description a URDF gives, so bodies, controllers and
// sensors are built alike. libsdformat resolves SDF's frames (poses relative_to any frame, axes
// expressed_in one); here every link is placed in its parent link's frame and every axis in the
// child link's, as URDF has them. Warnings are errors: an element libsdformat does not know
// would otherwise be dropped with a line on the console.
#include <algorithm>
#include <deque>
#include <filesystem>
#include <regex>

#include <fmt/format.h>
#include <sdf/sdf.hh>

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

struct sdf_reader {
    std::string file, text;
    core::source_loc at;
    std::vector<std::string> package_path;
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

    [[noreturn]] void rejected(const sdf::Errors& errors) const {
        const sdf::Error& e = errors.front();
        const std::string message = e.Message();
        core::source_loc where = place(e.FilePath().value_or(file), e.LineNumber().value_or(0));
        // some errors (a name used twice, an invalid inertia) carry no line but name the element,
        // in brackets or after "named"
        static const std::regex named(R"(\[([^\]]+)\]|named ([^\s.]+))");
        for (auto it = std::sregex_iterator(message.begin(), message.end(), named); it != std::sregex_iterator() && where.line == 0; ++it)
            if (const auto pos = text.find(fmt::format("name=\"{}\"", (*it)[1].matched ? (*it)[1].str() : (*it)[2].str())); pos != std::string::npos)
                where = place(file, static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) + 1);
        throw core::input_error(where, fmt::format("not a valid SDF model: {}", core::echo(message, 240)), "an SDF file libsdformat accepts, with one <model>");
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
                s = meshes.mesh_shape(resolve_model_path(m.Uri(), from, package_path, loc), {m.Scale().X(), m.Scale().Y(), m.Scale().Z()}, loc);
                break;
            }
            default:
                fail(g.Element(), fmt::format("{}: unsupported geometry", where), "box, cylinder, sphere or mesh");
        }
        return s;
    }

    link_model read_link(const sdf::Link& l) {
        link_model out;
        out.name = l.Name();
        const auto& inertial = l.Inertial();
        out.mass = inertial.MassMatrix().Mass();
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
            if (const sdf::Material* m = v.Material()) {
                const auto c = m->Diffuse();
                s.rgba = {c.R(), c.G(), c.B(), c.A()};
            }
            out.visuals.push_back(s);
        }
        for (uint64_t k = 0; k < l.CollisionCount(); ++k) out.collisions.push_back(placed(*l.CollisionByIndex(k), "collision"));
        return out;
    }

    joint_model read_joint(const sdf::Joint& j, const sdf::Model& model, const robot_model& r) {
        joint_model out;
        out.name = j.Name();
        switch (j.Type()) {
            case sdf::JointType::REVOLUTE: out.kind = joint_kind::revolute; break;
            case sdf::JointType::CONTINUOUS: out.kind = joint_kind::continuous; break;
            case sdf::JointType::PRISMATIC: out.kind = joint_kind::prismatic; break;
            case sdf::JointType::FIXED: out.kind = joint_kind::fixed; break;
            default:
                fail(j.Element(), fmt::format("joint '{}': its type is not supported", j.Name()), "revolute, continuous, prismatic or fixed");
        }
        out.parent = r.link_index(j.ParentLinkName());
        out.child = r.link_index(j.ChildLinkName());
        // URDF's joint sits at its child link's origin; an SDF joint placed elsewhere in its
        // child would move the hinge, which robot_model cannot say
        ignition::math::Pose3d in_child;
        if (const auto e = j.SemanticPose().Resolve(in_child, j.ChildLinkName()); !e.empty()) rejected(e);
        if (in_child.Pos().Length() > 1e-12)
            fail(j.Element(), fmt::format("joint '{}' is {} m from its child link's origin", j.Name(), in_child.Pos().Length()),
                 fmt::format("the joint at the origin of link '{}' (its <pose> relative_to the joint, as tools/make_sdf.py writes)", j.ChildLinkName()));
        ignition::math::Pose3d child;
        if (const auto e = model.LinkByName(j.ChildLinkName())->SemanticPose().Resolve(child, j.ParentLinkName()); !e.empty()) rejected(e);
        out.origin = to_transform(child);
        if (const sdf::JointAxis* a = j.Axis(0)) {
            ignition::math::Vector3d xyz;
            if (const auto e = a->ResolveXyz(xyz, j.ChildLinkName()); !e.empty()) rejected(e);
            out.axis = {xyz.X(), xyz.Y(), xyz.Z()};
            if (out.kind != joint_kind::continuous) out.lower = a->Lower(), out.upper = a->Upper();
            out.effort = a->Effort();
            out.velocity = a->MaxVelocity();
        }
        check_joint(out, place_of(j.Element()), file);
        return out;
    }
};

}  // namespace

robot_model load_sdf(const std::string& file, const core::source_loc& referenced_at, const std::vector<std::string>& package_path) {
    sdf_reader rd{file, core::read_input_file(file, referenced_at, "SDF file"), referenced_at, package_path, {}};
    sdf::ParserConfig config;
    config.SetWarningsPolicy(sdf::EnforcementPolicy::ERR);
    config.SetUnrecognizedElementsPolicy(sdf::EnforcementPolicy::ERR);
    sdf::Root root;
    sdf::Console::Instance()->SetQuiet(true);  // its errors come back to us, to be placed in the file
    if (const sdf::Errors errors = root.Load(file, config); !errors.empty()) rd.rejected(errors);
    const sdf::Model* model = root.Model();
    if (!model) throw core::input_error({file}, "no <model> in the SDF file", "an SDF file with one <model> (a <world> is a scene's business)");
    if (model->ModelCount() > 0) rd.fail(model->ModelByIndex(0)->Element(), "a nested <model>", "one <model> of links and joints");
    robot_model r;
    r.name = model->Name();
    r.file = file;
    // the root is the link no joint has as its child; links and joints breadth-first from it,
    // so parents are built first, as from a URDF
    std::vector<const sdf::Joint*> joints;
    for (uint64_t k = 0; k < model->JointCount(); ++k) {
        joints.push_back(model->JointByIndex(k));
        if (joints.back()->ParentLinkName() == "world")
            rd.fail(joints.back()->Element(), fmt::format("joint '{}' is attached to the world", joints.back()->Name()), "a free model (a scene's fixed_base welds it where it starts)");
    }
    std::vector<const sdf::Link*> roots;
    for (uint64_t k = 0; k < model->LinkCount(); ++k) {
        const sdf::Link* l = model->LinkByIndex(k);
        if (std::none_of(joints.begin(), joints.end(), [&](const sdf::Joint* j) { return j->ChildLinkName() == l->Name(); })) roots.push_back(l);
    }
    if (roots.size() != 1)
        rd.fail(model->Element(), fmt::format("model '{}' has {} links that are no joint's child", model->Name(), roots.size()), "one root link, every other link the child of one joint");
    std::deque<const sdf::Link*> todo{roots.front()};
    while (!todo.empty()) {
        const sdf::Link* l = todo.front();
        todo.pop_front();
        r.links.push_back(rd.read_link(*l));
        for (const sdf::Joint* j : joints)
            if (j->ParentLinkName() == l->Name()) todo.push_back(model->LinkByName(j->ChildLinkName()));
    }
    for (const auto& l : r.links)
        for (const sdf::Joint* j : joints)
            if (j->ParentLinkName() == l.name) r.joints.push_back(rd.read_joint(*j, *model, r));
    if (r.links.size() != model->LinkCount()) rd.fail(model->Element(), "links that joints do not connect to the root", "a tree of links");
    require_finite(r, referenced_at);
    return r;
}

}  // namespace neuroloop::world
