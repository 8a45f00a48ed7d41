#pragma once
// An object of the scene, made by kind from the registry in objects.cpp: static scenery adds
// geoms to the physics; scripted objects publish their state for each time.
#include <functional>
#include <memory>

#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/world/visual.hpp"
#include "neuroloop/world/world.hpp"
#include "neuroloop/world/world_spec.hpp"
#include "physics.hpp"

namespace neuroloop::world {

class scene_object {
public:
    virtual ~scene_object() = default;
    /// Binds what the object reads of other components' signals, once all are declared.
    virtual void connect(core::signal_bus& /*bus*/) {}
    /// Writes the object's channels for time t and reports what it started doing.
    virtual void publish(core::tick /*t*/, core::signal_bus& /*bus*/, std::vector<world_event>& /*events*/) {}
    /// Appends how the object looks at time t.
    virtual void visuals(core::tick /*t*/, std::vector<visual>& /*out*/) const {}
};

struct object_context {
    core::signal_bus& bus;
    physics& ph;
    std::uint64_t seed;                ///< the scenario's, for objects that behave at random
    core::signal_bus::component who;   ///< the writer of the object's signals
};

using object_factory = std::function<std::unique_ptr<scene_object>(const object_spec&, object_context&)>;

std::unique_ptr<scene_object> make_oscillator(const object_spec&, object_context&);
std::unique_ptr<scene_object> make_blinker(const object_spec&, object_context&);
std::unique_ptr<scene_object> make_ground(const object_spec&, object_context&);
std::unique_ptr<scene_object> make_box(const object_spec&, object_context&);
std::unique_ptr<scene_object> make_pole(const object_spec&, object_context&);
std::unique_ptr<scene_object> make_image(const object_spec&, object_context&);
std::unique_ptr<scene_object> make_actor(const object_spec&, object_context&);

/// The factory registered as `kind`, or nullptr.
const object_factory* find_object_kind(const std::string& kind);

}  // namespace neuroloop::world
