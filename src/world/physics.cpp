#include "physics.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <chrono>
#include <memory>
#include <mutex>

namespace neuroloop::world {

namespace {
constexpr int max_contacts_per_pair = 8;
constexpr std::size_t max_sensed_contacts = 4096;

// ODE aborts the process on an internal error (a body's quaternion that a blow-up made zero or
// not a number): thrown instead, through ODE's C++ frames, to end the step as a numerical failure
[[noreturn]] void throw_ode_message(int, const char* format, va_list args) {
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    throw ode_failure(text);
}

void init_ode_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        dSetErrorHandler(throw_ode_message);
        dSetDebugHandler(throw_ode_message);
    });
}
}  // namespace

physics::physics(const physics_spec& spec, std::uint64_t seed) : spec_(spec), dt_(core::to_s(spec.step)) {
    init_ode_once();
    // QuickStep reorders constraints with ODE's global generator: seed it from the scenario
    dRandSetSeed(static_cast<unsigned long>(seed));
    world_ = dWorldCreate();
    dWorldSetGravity(world_, spec.gravity[0], spec.gravity[1], spec.gravity[2]);
    dWorldSetERP(world_, spec.erp);
    dWorldSetCFM(world_, spec.cfm);
    dWorldSetQuickStepNumIterations(world_, spec.solver_iterations);
    dWorldSetContactSurfaceLayer(world_, 0.0005);
    dWorldSetContactMaxCorrectingVel(world_, 1.0);
    dWorldSetAutoDisableFlag(world_, 0);
    // a simple space walks geoms in insertion order: the same contacts in the same order each run
    space_ = dSimpleSpaceCreate(nullptr);
    contacts_ = dJointGroupCreate(0);
    feedback_.resize(max_sensed_contacts);
    feedback_use_.resize(max_sensed_contacts);
}

physics::~physics() {
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
}

geom_tag* physics::tag(dGeomID g, geom_tag t) {
    tags_.push_back(std::make_unique<geom_tag>(t));
    dGeomSetData(g, tags_.back().get());
    return tags_.back().get();
}

int physics::add_touch_slot() {
    touch_.push_back(0);
    return static_cast<int>(touch_.size() - 1);
}

void physics::near_callback(void* self, dGeomID a, dGeomID b) { static_cast<physics*>(self)->collide(a, b); }

void physics::collide(dGeomID a, dGeomID b) {
    const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (!ba && !bb) return;
    const auto* ta = static_cast<const geom_tag*>(dGeomGetData(a));
    const auto* tb = static_cast<const geom_tag*>(dGeomGetData(b));
    if (ta && tb && ta->robot >= 0 && ta->robot == tb->robot) {
        if (!ta->self_collide) return;
        if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
    }
    dContactGeom geoms[max_contacts_per_pair];
    const int n = dCollide(a, b, max_contacts_per_pair, geoms, sizeof(dContactGeom));
    const int slot_a = ta ? ta->touch_slot : -1, slot_b = tb ? tb->touch_slot : -1;
    for (int i = 0; i < n; ++i) {
        dContact c{};
        c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
        c.surface.mu = spec_.friction;
        c.surface.soft_erp = spec_.contact_erp;
        c.surface.soft_cfm = spec_.contact_cfm;
        c.geom = geoms[i];
        // scales (or passive wheels) make a snake slide easily along its body and grip across it
        const geom_tag* aniso = ta && ta->axial_friction >= 0 ? ta : tb && tb->axial_friction >= 0 ? tb : nullptr;
        if (aniso) {
            const dReal* r = dBodyGetRotation(aniso == ta ? ba : bb);
            const dReal* normal = geoms[i].normal;
            const dVector3 x = {r[0], r[4], r[8]};
            const dReal along = x[0] * normal[0] + x[1] * normal[1] + x[2] * normal[2];
            for (int k = 0; k < 3; ++k) c.fdir1[k] = x[k] - along * normal[k];
            if (dSafeNormalize3(c.fdir1)) {
                c.surface.mode |= dContactFDir1 | dContactMu2;
                c.surface.mu = aniso->axial_friction;
                c.surface.mu2 = spec_.friction;
            }
        }
        const dJointID j = dJointCreateContact(world_, contacts_, &c);
        dJointAttach(j, ba, bb);
        if ((slot_a >= 0 || slot_b >= 0) && feedback_n_ < feedback_.size()) {
            dJointSetFeedback(j, &feedback_[feedback_n_]);
            feedback_use_[feedback_n_++] = {slot_a, slot_b};
        }
    }
}

void physics::step() {
    feedback_n_ = 0;
    const auto t0 = std::chrono::steady_clock::now();
    dSpaceCollide(space_, this, &near_callback);
    try {
        dWorldQuickStep(world_, dt_);
    } catch (const ode_failure&) {
        dJointGroupEmpty(contacts_);
        throw;
    }
    dJointGroupEmpty(contacts_);  // the feedback records are ours and stay readable
    ode_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (auto& t : touch_) t = 0;
    for (std::size_t i = 0; i < feedback_n_; ++i) {
        const auto& f = feedback_[i];
        const auto& u = feedback_use_[i];
        // the contact's force: equal and opposite on two bodies, all on the one body when the
        // other side is static scenery (a pole that reports touch)
        const double force = std::max(std::sqrt(f.f1[0] * f.f1[0] + f.f1[1] * f.f1[1] + f.f1[2] * f.f1[2]),
                                      std::sqrt(f.f2[0] * f.f2[0] + f.f2[1] * f.f2[1] + f.f2[2] * f.f2[2]));
        if (u.slot_a >= 0) touch_[u.slot_a] += force;
        if (u.slot_b >= 0) touch_[u.slot_b] += force;
    }
}

}  // namespace neuroloop::world
