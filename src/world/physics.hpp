#pragma once
// The ODE world every body lives in: one space, a contact joint group refilled each substep,
// QuickStep. Owners of geoms tag them so the contact callback can skip a robot's own links and
// credit contact forces to the links that report touch.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include <ode/ode.h>

#include "neuroloop/world/world_spec.hpp"

namespace neuroloop::world {

/// ODE's own report of an internal error, which it would otherwise abort on.
struct ode_failure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Stored as a geom's data: who owns it, and where its contact force is summed (or -1).
struct geom_tag {
    int robot = -1;  ///< -1 for static scenery
    int touch_slot = -1;
    bool self_collide = false;
    double axial_friction = -1;  ///< μ along the body's x axis, when it differs from across it
};

class physics {
public:
    physics(const physics_spec& spec, std::uint64_t seed);
    ~physics();
    physics(const physics&) = delete;
    physics& operator=(const physics&) = delete;

    dWorldID world() const { return world_; }
    dSpaceID space() const { return space_; }
    double dt() const { return dt_; }

    /// Tags live as long as the physics; the returned pointer is stable.
    geom_tag* tag(dGeomID g, geom_tag t);
    /// A slot in which the normal contact force on tagged geoms is summed each substep.
    int add_touch_slot();
    double touch(int slot) const { return touch_[slot]; }

    /// One substep: collide, solve, clear contacts. Performs no allocation.
    /// Throws ode_failure where ODE meets a state it cannot step (after a blow-up).
    void step();
    /// Wall seconds spent inside ODE's collide and solve, so the cost of the layer around it is known.
    double ode_seconds() const { return ode_s_; }

private:
    static void near_callback(void* self, dGeomID a, dGeomID b);
    void collide(dGeomID a, dGeomID b);

    physics_spec spec_;
    double dt_;
    dWorldID world_;
    dSpaceID space_;
    dJointGroupID contacts_;
    std::vector<std::unique_ptr<geom_tag>> tags_;
    std::vector<double> touch_;
    struct feedback_use {
        int slot_a, slot_b;
    };
    std::vector<dJointFeedback> feedback_;
    std::vector<feedback_use> feedback_use_;
    std::size_t feedback_n_ = 0;
    double ode_s_ = 0;
};

}  // namespace neuroloop::world
