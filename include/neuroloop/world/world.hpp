#pragma once
// The world: scripted objects whose state is a function of time (targets moving on a sine,
// blinking LEDs), published on the signal bus as world.<object>.<quantity>. Rigid-body physics
// with URDF robots extends this module.
#include <memory>
#include <string>
#include <vector>

#include "neuroloop/core/settings.hpp"
#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/core/ticks.hpp"

namespace neuroloop::world {

struct object_spec {
    std::string name, kind;
    core::settings settings;
    core::source_loc loc, kind_loc;
};

struct world_spec {
    std::vector<object_spec> objects;
};

/// A scripted object: publishes its quantities for time t.
class scripted_object {
public:
    virtual ~scripted_object() = default;
    virtual void publish(core::tick t, core::signal_bus& bus) const = 0;
};

class world {
public:
    /// Builds the objects and declares their channels on `bus`; throws input_error.
    world(const world_spec& spec, core::signal_bus& bus);
    /// Advances to time t (the end of the step) and writes the objects' channels.
    void advance(core::tick t, core::signal_bus& bus) const;
    bool empty() const { return objects_.empty(); }

private:
    std::vector<std::unique_ptr<scripted_object>> objects_;
};

/// Names of the registered object kinds.
std::vector<std::string> object_kinds();

}  // namespace neuroloop::world
