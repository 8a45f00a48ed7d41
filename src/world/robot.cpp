// GCC 12 warns inside its own AVX-512 intrinsics when Eigen's dense solvers are built with
// -march=native (a known false positive of -Wmaybe-uninitialized); before any include, as
// the intrinsics arrive with the first Eigen header
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "robot.hpp"

#include <cmath>
#include <numeric>

#include <Eigen/Dense>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"

namespace neuroloop::world {

namespace {

void set_body_pose(dBodyID b, const transform& t) {
    dBodySetPosition(b, t.translation().x(), t.translation().y(), t.translation().z());
    dMatrix3 r;
    const Eigen::Matrix3d& m = t.linear();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) r[i * 4 + j] = j < 3 ? m(i, j) : 0;
    dBodySetRotation(b, r);
}

transform body_pose(dBodyID b) {
    if (!b) return transform::Identity();
    const dReal* p = dBodyGetPosition(b);
    const dReal* r = dBodyGetRotation(b);
    transform t = transform::Identity();
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) t.linear()(i, j) = r[i * 4 + j];
    return t;
}

transform from_xyz_rpy(const std::array<double, 3>& xyz, const std::array<double, 3>& rpy) {
    transform t = transform::Identity();
    t.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    t.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return t;
}

/// The child's motion at angle q: a rotation about the axis through the joint's anchor, or a
/// translation along it; the passive joints start where the file puts them.
transform joint_motion(const joint_model& j, double q) {
    transform t = transform::Identity();
    if (j.kind == joint_kind::prismatic) {
        t.translation() = j.axis * q;
    } else if (j.actuated()) {
        t.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
        t.translation() = j.anchor - t.linear() * j.anchor;
    }
    return t;
}

void set_motor(dJointID id, bool hinge, double velocity, double fmax) {
    if (hinge) {
        dJointSetHingeParam(id, dParamVel, velocity);
        dJointSetHingeParam(id, dParamFMax, fmax);
    } else {
        dJointSetSliderParam(id, dParamVel, velocity);
        dJointSetSliderParam(id, dParamFMax, fmax);
    }
}

double shape_volume(const shape& s) {
    switch (s.kind) {
        case shape_kind::box:
        case shape_kind::mesh: return s.size.prod();  // a mesh: its bounding box's
        case shape_kind::cylinder: return M_PI * s.size.x() * s.size.x() * s.size.y();
        case shape_kind::sphere: return 4.0 / 3 * M_PI * std::pow(s.size.x(), 3);
    }
    return 0;
}

// the corners of a shape's bounds, placed at `pose`, added to `box`
void add_bounds(Eigen::AlignedBox3d& box, const transform& pose, const shape& s) {
    Eigen::Vector3d lo, hi;
    if (s.kind == shape_kind::mesh) {
        lo = hi = s.mesh->positions.front().cast<double>();
        for (const auto& p : s.mesh->positions) lo = lo.cwiseMin(p.cast<double>()), hi = hi.cwiseMax(p.cast<double>());
    } else {
        const Eigen::Vector3d half = s.kind == shape_kind::box ? Eigen::Vector3d(s.size / 2)
                                     : s.kind == shape_kind::cylinder ? Eigen::Vector3d(s.size.x(), s.size.x(), s.size.y() / 2)
                                                                       : Eigen::Vector3d::Constant(s.size.x());
        lo = -half, hi = half;
    }
    for (int k = 0; k < 8; ++k) box.extend(pose * Eigen::Vector3d(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z()));
}

}  // namespace

robot::robot(const robot_spec& spec, robot_model model, int index, physics& ph, core::signal_bus& bus, core::tick loop_step)
    : spec_(spec), model_(std::move(model)),
      sense_period_(std::max<core::tick>(1, static_cast<core::tick>(std::llround(core::ticks_per_s / spec_.sensor_rate_hz)))) {
    std::vector<double> q0(model_.joints.size(), 0.0);
    for (const auto& [name, value] : spec_.initial_rad) {
        const int j = model_.joint_index(name);
        if (j < 0 || !model_.joints[j].commanded())
            throw core::input_error(spec_.initial_loc, fmt::format("robot '{}': no movable joint '{}'{}", spec_.name, name, core::did_you_mean(name, joint_names())),
                                    "a joint of " + model_.file);
        q0[j] = value;
    }
    for (std::size_t j = 0; j < model_.joints.size(); ++j)
        if (const auto& m = model_.joints[j].mimic; m.leader >= 0) q0[j] = m.multiplier * q0[static_cast<std::size_t>(m.leader)] + m.offset;
    // link frames in the world at the initial joint angles
    std::vector<transform> link_world(model_.links.size(), transform::Identity());
    link_world[model_.root] = from_xyz_rpy(spec_.xyz_m, spec_.rpy_rad) * model_.root_in_model;
    for (std::size_t j = 0; j < model_.joints.size(); ++j) {
        const auto& jm = model_.joints[j];
        if (!jm.closes_loop) link_world[jm.child] = link_world[jm.parent] * jm.origin * joint_motion(jm, q0[j]);
    }
    // sense() runs at the end of loop steps that fall on its period
    const auto sensed_every = std::lcm(sense_period_, loop_step);
    me_ = bus.declare_component(fmt::format("robot '{}'", spec_.name), spec_.loc, static_cast<double>(core::ticks_per_s) / static_cast<double>(sensed_every));
    build_bodies(ph, link_world, index);
    build_joints(ph, link_world, q0, bus);
    declare_virtual_joints(bus);
    declare_sensors(ph, bus);
}

robot::~robot() {
    for (dGeomID g : geoms_) dGeomDestroy(g);
    for (dTriMeshDataID d : trimesh_data_) dGeomTriMeshDataDestroy(d);
}

std::vector<std::string> robot::joint_names() const {
    std::vector<std::string> out;
    for (const auto& j : model_.joints)
        if (j.commanded()) out.push_back(j.name);
    return out;
}

void robot::build_bodies(physics& ph, const std::vector<transform>& link_world, int index) {
    const auto n = model_.links.size();
    std::vector<int> group(n, -1);  // the link that carries each link's body
    group[model_.root] = model_.root;
    for (const auto& j : model_.joints)
        if (!j.closes_loop) group[j.child] = j.kind == joint_kind::fixed ? group[j.parent] : j.child;
    body_of_link_.assign(n, -1);
    body_to_link_.assign(n, transform::Identity());
    for (std::size_t g = 0; g < n; ++g) {
        if (group[g] != static_cast<int>(g)) continue;
        // mass, centre and inertia of the links in this group, in the group link's frame
        const transform world_from_group = link_world[g];
        double m = 0;
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (std::size_t l = 0; l < n; ++l)
            if (group[l] == static_cast<int>(g)) {
                const transform in_group = world_from_group.inverse() * link_world[l] * model_.links[l].inertial;
                m += model_.links[l].mass;
                c += model_.links[l].mass * in_group.translation();
            }
        c = m > 0 ? Eigen::Vector3d(c / m) : Eigen::Vector3d::Zero();
        Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
        for (std::size_t l = 0; l < n; ++l)
            if (group[l] == static_cast<int>(g)) {
                const auto& lm = model_.links[l];
                const transform in_group = world_from_group.inverse() * link_world[l] * lm.inertial;
                const Eigen::Matrix3d r = in_group.linear();
                const Eigen::Vector3d d = in_group.translation() - c;
                inertia += r * lm.inertia * r.transpose() + lm.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
            }
        const bool fixed_to_world = model_.links[g].name == "world";
        if (m <= 0 && !fixed_to_world) {
            // a moving body without <inertial> (a file written for drawing, not simulation) weighs
            // what its shapes would in water; one without shapes (a sensor mount) is a 1 g, 1 cm sphere
            Eigen::AlignedBox3d box;
            double volume = 0;
            for (std::size_t l = 0; l < n; ++l)
                if (group[l] == static_cast<int>(g)) {
                    const auto& lm = model_.links[l];
                    for (const auto& s : lm.collisions.empty() ? lm.visuals : lm.collisions) {
                        volume += shape_volume(s);
                        add_bounds(box, world_from_group.inverse() * link_world[l] * s.origin, s);
                    }
                }
            if (volume > 0) {
                m = 1000 * volume;
                c = box.center();
                const Eigen::Vector3d e = box.sizes();
                inertia = (m / 12 * Eigen::Vector3d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(), e.x() * e.x() + e.y() * e.y())).asDiagonal();
                fmt::print(stderr, "neuroloop: warning: {}: link '{}' has no <inertial>: given the mass of its shapes in water, {:.3g} kg\n", model_.file, model_.links[g].name, m);
            } else {
                m = 1e-3;
                inertia = Eigen::Matrix3d::Identity() * (0.4 * m * 1e-4);
            }
        }
        dMass mass;
        dMassSetZero(&mass);
        if (!fixed_to_world) dMassSetParameters(&mass, m, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2), inertia(1, 2));
        if (!fixed_to_world && !dMassCheck(&mass))
            throw core::input_error(spec_.urdf_loc, fmt::format("{}: link '{}': the inertia is not physical (not positive definite or violates the triangle inequality)",
                                                                model_.file, model_.links[g].name),
                                    "a valid <inertia> for every link with mass");
        // a root link named "world" is the ground itself, as in ROS: what is fixed to it is static
        const dBodyID b = fixed_to_world ? nullptr : dBodyCreate(ph.world());
        transform world_from_body = transform::Identity();
        if (b) {
            dBodySetMass(b, &mass);
            world_from_body = world_from_group;
            world_from_body.translation() = world_from_group * c;
            set_body_pose(b, world_from_body);
        }
        const int bi = static_cast<int>(bodies_.size());
        bodies_.push_back({b, model_.links[g].name});
        for (std::size_t l = 0; l < n; ++l) {
            if (group[l] != static_cast<int>(g)) continue;
            body_of_link_[l] = bi;
            body_to_link_[l] = world_from_body.inverse() * link_world[l];
            for (const auto& s : model_.links[l].collisions) {
                dGeomID geom = nullptr;
                switch (s.kind) {
                    case shape_kind::box: geom = dCreateBox(ph.space(), s.size.x(), s.size.y(), s.size.z()); break;
                    case shape_kind::cylinder: geom = dCreateCylinder(ph.space(), s.size.x(), s.size.y()); break;
                    case shape_kind::sphere: geom = dCreateSphere(ph.space(), s.size.x()); break;
                    case shape_kind::mesh: {
                        auto& v = trimesh_vertices_.emplace_back();
                        auto& ix = trimesh_indices_.emplace_back();
                        for (const auto& p : s.mesh->positions) v.insert(v.end(), {p.x(), p.y(), p.z()});
                        for (const auto& t : s.mesh->triangles) ix.insert(ix.end(), {t[0], t[1], t[2]});
                        const dTriMeshDataID data = dGeomTriMeshDataCreate();
                        dGeomTriMeshDataBuildSingle(data, v.data(), 3 * sizeof(float), static_cast<int>(v.size() / 3), ix.data(),
                                                    static_cast<int>(ix.size()), 3 * sizeof(dTriIndex));
                        trimesh_data_.push_back(data);
                        geom = dCreateTriMesh(ph.space(), data, nullptr, nullptr, nullptr);
                        break;
                    }
                }
                const transform off = body_to_link_[l] * s.origin;
                dMatrix3 r;
                for (int i = 0; i < 3; ++i)
                    for (int k = 0; k < 4; ++k) r[i * 4 + k] = k < 3 ? off.linear()(i, k) : 0;
                if (b) {
                    dGeomSetBody(geom, b);
                    dGeomSetOffsetPosition(geom, off.translation().x(), off.translation().y(), off.translation().z());
                    dGeomSetOffsetRotation(geom, r);
                } else {
                    dGeomSetPosition(geom, off.translation().x(), off.translation().y(), off.translation().z());
                    dGeomSetRotation(geom, r);
                }
                ph.tag(geom, {index, -1, spec_.self_collide, b ? spec_.axial_friction : -1});
                geoms_.push_back(geom);
                geom_link_.push_back(static_cast<int>(l));
            }
        }
    }
}

void robot::build_joints(physics& ph, const std::vector<transform>& link_world, const std::vector<double>& q0, core::signal_bus& bus) {
    if (spec_.fixed_base) {
        if (const dBodyID root = bodies_[body_of_link_[model_.root]].body) {  // a "world" root is static already
            const dJointID weld = dJointCreateFixed(ph.world(), nullptr);
            dJointAttach(weld, root, nullptr);
            dJointSetFixed(weld);
        }
    }
    std::vector<std::size_t> actuator_of(model_.joints.size(), 0);
    for (std::size_t j = 0; j < model_.joints.size(); ++j) {
        const auto& jm = model_.joints[j];
        const dBodyID parent = bodies_[body_of_link_[jm.parent]].body, child = bodies_[body_of_link_[jm.child]].body;
        if (jm.kind == joint_kind::fixed && jm.closes_loop && parent != child) {
            const dJointID weld = dJointCreateFixed(ph.world(), nullptr);
            dJointAttach(weld, child, parent);
            dJointSetFixed(weld);
        }
        if (jm.kind == joint_kind::fixed || jm.kind == joint_kind::floating) continue;
        const Eigen::Vector3d anchor = link_world[jm.child] * jm.anchor;
        const Eigen::Vector3d axis = link_world[jm.child].linear() * jm.axis, axis2 = link_world[jm.child].linear() * jm.axis2;
        if (!jm.actuated()) {
            // passive: a ball, a universal (a cross of two hinges) or ODE's hinge-2
            dJointID id;
            if (jm.kind == joint_kind::ball) {
                id = dJointCreateBall(ph.world(), nullptr);
                dJointAttach(id, child, parent);
                dJointSetBallAnchor(id, anchor.x(), anchor.y(), anchor.z());
            } else if (jm.kind == joint_kind::universal) {
                id = dJointCreateUniversal(ph.world(), nullptr);
                dJointAttach(id, child, parent);
                dJointSetUniversalAnchor(id, anchor.x(), anchor.y(), anchor.z());
                dJointSetUniversalAxis1(id, axis.x(), axis.y(), axis.z());
                dJointSetUniversalAxis2(id, axis2.x(), axis2.y(), axis2.z());
            } else {
                id = dJointCreateHinge2(ph.world(), nullptr);
                dJointAttach(id, parent, child);  // hinge-2's first axis turns with body 1
                dJointSetHinge2Anchor(id, anchor.x(), anchor.y(), anchor.z());
                const dReal a1[3] = {axis.x(), axis.y(), axis.z()}, a2[3] = {axis2.x(), axis2.y(), axis2.z()};
                dJointSetHinge2Axes(id, a1, a2);
            }
            continue;
        }
        const bool hinge = jm.kind != joint_kind::prismatic;
        dJointID id;
        if (hinge) {
            id = dJointCreateHinge(ph.world(), nullptr);
            dJointAttach(id, child, parent);  // ODE measures body 1 relative to body 2
            dJointSetHingeAnchor(id, anchor.x(), anchor.y(), anchor.z());
            dJointSetHingeAxis(id, axis.x(), axis.y(), axis.z());
        } else {
            id = dJointCreateSlider(ph.world(), nullptr);
            dJointAttach(id, child, parent);  // ODE measures body 1 relative to body 2
            dJointSetSliderAxis(id, axis.x(), axis.y(), axis.z());
        }
        if (jm.kind != joint_kind::continuous) {
            // ODE measures from the attach pose, and hinge stops must lie within ±π of it; a
            // side the file leaves open has no stop
            const double lo = jm.lower - q0[j], hi = jm.upper - q0[j];
            if (hinge) {
                if (std::isfinite(lo)) dJointSetHingeParam(id, dParamLoStop, std::max(lo, -M_PI));
                if (std::isfinite(hi)) dJointSetHingeParam(id, dParamHiStop, std::min(hi, M_PI));
            } else {
                if (std::isfinite(lo)) dJointSetSliderParam(id, dParamLoStop, lo);
                if (std::isfinite(hi)) dJointSetSliderParam(id, dParamHiStop, hi);
            }
        }
        joint_control ctl = spec_.default_control;
        for (const auto& [name, c] : spec_.joint_controls)
            if (name == jm.name) ctl = c;
        const std::string base = fmt::format("world.{}.{}", spec_.name, jm.name);
        // commands start at the initial angles, so a robot with no motor program holds its pose;
        // a mimic joint has no command of its own
        const std::size_t command = jm.commanded() ? bus.declare_input(fmt::format("cmd.{}.{}", spec_.name, jm.name), me_, q0[j]) : no_command;
        actuator_of[j] = actuators_.size();
        actuators_.push_back({j, id, hinge, q0[j], ctl, command, bus.declare_output(base + ".angle", me_, q0[j]), bus.declare_output(base + ".velocity", me_), 0, 0, {}, no_command});
    }
    // a leader may come after its follower in the tree
    for (auto& a : actuators_)
        if (const int leader = model_.joints[a.joint].mimic.leader; leader >= 0) a.leader = actuator_of[static_cast<std::size_t>(leader)];
    for (const auto& [name, c] : spec_.joint_controls) {
        const int j = model_.joint_index(name);
        if (j < 0 || !model_.joints[j].commanded())
            throw core::input_error(spec_.controls_loc, fmt::format("robot '{}': no movable joint '{}'{}", spec_.name, name, core::did_you_mean(name, joint_names())),
                                    "a joint of " + model_.file);
    }
}

void robot::declare_sensors(physics& ph, core::signal_bus& bus) {
    for (const auto& name : spec_.touch_links) {
        const int l = model_.link_index(name);
        if (l < 0) {
            std::vector<std::string> links;
            for (const auto& lm : model_.links) links.push_back(lm.name);
            throw core::input_error(spec_.touch_loc, fmt::format("robot '{}': no link '{}'{}", spec_.name, name, core::did_you_mean(name, links)), "a link of " + model_.file);
        }
        const int slot = ph.add_touch_slot();
        for (std::size_t g = 0; g < geoms_.size(); ++g)
            if (body_of_link_[geom_link_[g]] == body_of_link_[l]) static_cast<geom_tag*>(dGeomGetData(geoms_[g]))->touch_slot = slot;
        touch_.push_back({slot, bus.declare_output(fmt::format("world.{}.{}.touch", spec_.name, name), me_)});
    }
    const std::string base = fmt::format("world.{}.", spec_.name);
    // consecutive channels: sense() writes pose_out_ + k, com_out_ + k, imu_out_ + k
    pose_out_ = bus.declare_output(base + "pos.x", me_);
    bus.declare_output(base + "pos.y", me_);
    bus.declare_output(base + "pos.z", me_);
    com_out_ = bus.declare_output(base + "com.x", me_);
    bus.declare_output(base + "com.y", me_);
    bus.declare_output(base + "com.z", me_);
    imu_out_ = bus.declare_output(base + "imu.roll", me_);
    for (const char* q : {"imu.pitch", "imu.yaw", "imu.wx", "imu.wy", "imu.wz", "imu.ax", "imu.ay", "imu.az"}) bus.declare_output(base + q, me_);
}

void robot::declare_virtual_joints(core::signal_bus& bus) {
    if (spec_.virtual_joints.empty()) return;
    // M maps virtual commands to the real joints' targets; its pseudo-inverse reads them back
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(actuators_.size()), static_cast<Eigen::Index>(spec_.virtual_joints.size()));
    for (std::size_t v = 0; v < spec_.virtual_joints.size(); ++v)
        for (const auto& [joint, c] : spec_.virtual_joints[v].coefficients) {
            std::size_t a = 0;
            while (a < actuators_.size() && model_.joints[actuators_[a].joint].name != joint) ++a;
            if (a == actuators_.size())
                throw core::input_error(spec_.virtual_loc, fmt::format("robot '{}': virtual joint '{}' names no movable joint '{}'{}", spec_.name,
                                                                       spec_.virtual_joints[v].name, joint, core::did_you_mean(joint, joint_names())),
                                        "a joint of " + model_.file);
            m(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(v)) = c;
        }
    // virtual joints act on distinct combinations, so MᵀM is invertible
    const Eigen::MatrixXd pinv = (m.transpose() * m).ldlt().solve(m.transpose());
    Eigen::VectorXd q0(m.rows());
    for (std::size_t a = 0; a < actuators_.size(); ++a) q0(static_cast<Eigen::Index>(a)) = actuators_[a].offset;
    const Eigen::VectorXd v0 = pinv * q0;
    for (std::size_t v = 0; v < spec_.virtual_joints.size(); ++v) {
        const auto& name = spec_.virtual_joints[v].name;
        const std::size_t cmd = bus.declare_input(fmt::format("cmd.{}.{}", spec_.name, name), me_, v0(static_cast<Eigen::Index>(v)));
        virtual_readout r{bus.declare_output(fmt::format("world.{}.{}.angle", spec_.name, name), me_, v0(static_cast<Eigen::Index>(v))), {}};
        for (std::size_t a = 0; a < actuators_.size(); ++a) {
            const double c = m(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(v)), w = pinv(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(a));
            if (c != 0) actuators_[a].composed.emplace_back(cmd, c);
            if (std::abs(w) > 1e-12) r.weights.emplace_back(a, w);
        }
        virtual_.push_back(std::move(r));
    }
}

double robot::joint_angle(std::size_t i) const {
    const auto& a = actuators_[i];
    return a.offset + (a.hinge ? dJointGetHingeAngle(a.id) : dJointGetSliderPosition(a.id));
}

double robot::joint_velocity(std::size_t i) const {
    const auto& a = actuators_[i];
    return a.hinge ? dJointGetHingeAngleRate(a.id) : dJointGetSliderPositionRate(a.id);
}

void robot::control(core::signal_bus& bus, double dt, double t_ms) {
    // a command that is not finite would reach ODE, which aborts on it: note it for the loop's
    // numerical failure and hold the joint meanwhile
    const auto command = [&](std::size_t channel) {
        const double v = bus.read(channel);
        if (!std::isfinite(v)) bus.note_not_finite(channel, t_ms);
        return v;
    };
    for (std::size_t i = 0; i < actuators_.size(); ++i) {
        auto& a = actuators_[i];
        const auto& jm = model_.joints[a.joint];
        if (a.control.kind == control_kind::passive) {
            // no motor: the joint's own friction holds it, its damping slows it
            set_motor(a.id, a.hinge, 0, jm.friction);
            const double damping = -jm.damping * joint_velocity(i);
            if (damping != 0) a.hinge ? dJointAddHingeTorque(a.id, damping) : dJointAddSliderForce(a.id, damping);
            continue;
        }
        double target;
        if (a.leader != no_command) {
            target = jm.mimic.multiplier * joint_angle(a.leader) + jm.mimic.offset;
        } else if (!a.composed.empty()) {
            target = 0;
            for (const auto& [cmd, c] : a.composed) target += c * command(cmd);
        } else {
            target = command(a.command);
        }
        double v;
        if (!std::isfinite(target)) {
            v = 0;
        } else if (a.control.kind == control_kind::velocity) {
            v = target;
        } else {
            const double e = target - joint_angle(i);
            a.integral += e * dt;
            // anti-windup: the integral alone never asks for more than the velocity limit
            if (a.control.ki > 0) a.integral = std::clamp(a.integral, -jm.velocity / a.control.ki, jm.velocity / a.control.ki);
            v = a.control.kp * e + a.control.ki * a.integral + a.control.kd * (e - a.previous_error) / dt;
            a.previous_error = e;
        }
        // an effort the file leaves unlimited is the controller's own (ODE cannot solve a motor of
        // unbounded force against a joint stop or a contact)
        set_motor(a.id, a.hinge, std::clamp(v, -jm.velocity, jm.velocity), std::isfinite(jm.effort) ? jm.effort : a.control.max_effort);
    }
}

void robot::sense(core::tick t, const physics& ph, core::signal_bus& bus) {
    if (t % sense_period_ != 0) return;
    for (std::size_t i = 0; i < actuators_.size(); ++i) {
        bus.write(actuators_[i].angle_out, joint_angle(i));
        bus.write(actuators_[i].velocity_out, joint_velocity(i));
    }
    for (const auto& s : touch_) bus.write(s.out, ph.touch(s.slot));
    for (const auto& v : virtual_) {
        double angle = 0;
        for (const auto& [a, w] : v.weights) angle += w * joint_angle(a);
        bus.write(v.out, angle);
    }
    const dBodyID root = bodies_[body_of_link_[model_.root]].body;
    const transform pose = link_pose(model_.root);
    for (int k = 0; k < 3; ++k) bus.write(pose_out_ + k, pose.translation()[k]);
    // the whole body's centre of mass: a climbing snake's height, whatever its head does
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    double mass = 0;
    for (const auto& b : bodies_) {
        if (!b.body) continue;
        dMass m;
        dBodyGetMass(b.body, &m);
        const dReal* p = dBodyGetPosition(b.body);
        moment += m.mass * Eigen::Vector3d(p[0], p[1], p[2]);
        mass += m.mass;
    }
    const Eigen::Vector3d com = mass > 0 ? Eigen::Vector3d(moment / mass) : pose.translation();
    for (int k = 0; k < 3; ++k) bus.write(com_out_ + k, com[k]);
    if (!root) return;
    // IMU at the root link: orientation as roll, pitch, yaw; rates and proper acceleration in its frame
    const Eigen::Matrix3d r = pose.linear();
    const double roll = std::atan2(r(2, 1), r(2, 2)), pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), yaw = std::atan2(r(1, 0), r(0, 0));
    const dReal* w = dBodyGetAngularVel(root);
    const dReal* v = dBodyGetLinearVel(root);
    const Eigen::Vector3d vel(v[0], v[1], v[2]);
    const double span = core::to_s(t - last_sense_);
    Eigen::Vector3d g;
    dWorldGetGravity(dBodyGetWorld(root), g.data());
    const Eigen::Vector3d accel = span > 0 ? Eigen::Vector3d((vel - last_velocity_) / span) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d w_local = r.transpose() * Eigen::Vector3d(w[0], w[1], w[2]);
    const Eigen::Vector3d a_local = r.transpose() * (accel - g);
    const double imu[9] = {roll, pitch, yaw, w_local.x(), w_local.y(), w_local.z(), a_local.x(), a_local.y(), a_local.z()};
    for (int k = 0; k < 9; ++k) bus.write(imu_out_ + k, imu[k]);
    last_velocity_ = vel;
    last_sense_ = t;
}

std::string robot::check(double max_speed) const {
    for (const auto& b : bodies_) {
        if (!b.body) continue;
        const dReal* p = dBodyGetPosition(b.body);
        const dReal* v = dBodyGetLinearVel(b.body);
        const dReal* w = dBodyGetAngularVel(b.body);
        bool finite = true;
        for (int k = 0; k < 3; ++k) finite &= std::isfinite(p[k]) && std::isfinite(v[k]) && std::isfinite(w[k]);
        const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (!finite) return fmt::format("world.{}.{}: position or velocity is not finite", spec_.name, b.name);
        if (speed > max_speed) return fmt::format("world.{}.{}: speed {:.3g} m/s exceeds {} m/s", spec_.name, b.name, speed, max_speed);
    }
    return {};
}

transform robot::link_pose(int link) const { return body_pose(bodies_[body_of_link_[link]].body) * body_to_link_[link]; }

}  // namespace neuroloop::world
