// The world's step: for each physics substep, controllers read the published commands, then
// ODE collides and solves; after the last substep the bodies are checked, the sensors publish
// and the scripted objects write their state for the end of the step.
#include "neuroloop/world/world.hpp"

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"
#include "robot.hpp"
#include "scene_object.hpp"

namespace neuroloop::world {

struct world::impl {
    physics_spec physics_settings;
    physics ph;
    std::vector<std::unique_ptr<robot>> robots;
    std::vector<std::unique_ptr<scene_object>> objects;
    core::tick now = 0;
    std::string failure;
    std::vector<world_event> events;

    impl(const world_spec& spec, std::uint64_t seed) : physics_settings(spec.physics), ph(spec.physics, seed) {}

    const robot* find(const std::string& name) const {
        for (const auto& r : robots)
            if (r->name() == name) return r.get();
        return nullptr;
    }
};

world::world(const world_spec& spec, core::tick loop_step, std::uint64_t seed, core::signal_bus& bus)
    : impl_(std::make_unique<impl>(spec, seed)) {
    if (loop_step % spec.physics.step != 0)
        throw core::input_error(spec.physics.step_loc,
                                fmt::format("physics step {} ms does not divide the loop step {} ms", core::to_ms(spec.physics.step), core::to_ms(loop_step)),
                                "a physics step_ms that divides the loop's step_ms");
    object_context ctx{bus, impl_->ph, seed, 0};
    for (const auto& o : spec.objects) {
        const object_factory* make = find_object_kind(o.kind);
        if (!make)
            throw core::input_error(o.kind_loc, fmt::format("unknown object kind '{}'{}", o.kind, core::did_you_mean(o.kind, object_kinds())),
                                    core::one_of(object_kinds()));
        ctx.who = bus.declare_component(fmt::format("object '{}'", o.name), o.loc, static_cast<double>(core::ticks_per_s) / static_cast<double>(loop_step));
        impl_->objects.push_back((*make)(o, ctx));
    }
    for (const auto& e : spec.external_robots) {
        if (std::any_of(spec.robots.begin(), spec.robots.end(), [&](const robot_spec& r) { return r.name == e.name; }))
            throw core::input_error(e.loc, fmt::format("a second robot named '{}'", e.name), "unique robot names");
        // its channels, as a simulated robot's; the ROS 2 bridge carries them to and from the robot
        const auto who = bus.declare_component(fmt::format("robot '{}' (external)", e.name), e.loc);
        for (const auto& j : e.joints) {
            bus.declare_output(fmt::format("world.{}.{}.angle", e.name, j), who);
            bus.declare_output(fmt::format("world.{}.{}.velocity", e.name, j), who);
            bus.declare_input(fmt::format("cmd.{}.{}", e.name, j), who);
        }
    }
    external_ = spec.external_robots;
    for (const auto& r : spec.robots) {
        if (impl_->find(r.name)) throw core::input_error(r.loc, fmt::format("a second robot named '{}'", r.name), "unique robot names");
        impl_->robots.push_back(std::make_unique<robot>(r, load_robot_model(r.urdf, r.urdf_loc, spec.package_path), static_cast<int>(impl_->robots.size()), impl_->ph, bus, loop_step));
        impl_->robots.back()->sense(0, impl_->ph, bus);
    }
}

world::~world() = default;

void world::connect(core::signal_bus& bus) {
    for (const auto& o : impl_->objects) o->connect(bus);
}

void world::advance(core::tick t, core::signal_bus& bus) {
    auto& w = *impl_;
    if (!w.failure.empty()) return;
    if (!w.robots.empty()) {
        const core::tick sub = w.physics_settings.step;
        for (; w.now + sub <= t; w.now += sub) {
            for (auto& r : w.robots) r->control(bus, w.ph.dt(), core::to_ms(w.now));
            try {
                w.ph.step();
            } catch (const ode_failure& e) {
                // the body that blew up, where one is not finite yet; else what ODE said
                for (const auto& r : w.robots)
                    if (auto f = r->check(w.physics_settings.max_speed_mps); !f.empty() && w.failure.empty()) w.failure = f;
                if (w.failure.empty()) w.failure = fmt::format("world: ODE could not step: {}", e.what());
                return;
            }
        }
        for (const auto& r : w.robots)
            if (auto f = r->check(w.physics_settings.max_speed_mps); !f.empty()) {
                w.failure = f;
                return;
            }
        for (auto& r : w.robots) r->sense(t, w.ph, bus);
    }
    w.now = t;
    for (const auto& o : w.objects) o->publish(t, bus, w.events);
}

const std::string& world::failure() const { return impl_->failure; }
bool world::empty() const { return impl_->objects.empty() && impl_->robots.empty(); }

std::vector<std::string> world::robot_names() const {
    std::vector<std::string> out;
    for (const auto& r : impl_->robots) out.push_back(r->name());
    return out;
}

std::vector<std::string> world::joint_names(const std::string& robot) const {
    const auto* r = impl_->find(robot);
    return r ? r->joint_names() : std::vector<std::string>{};
}

transform world::link_pose(const std::string& robot, const std::string& link) const {
    const auto* r = impl_->find(robot);
    const int l = r ? r->model().link_index(link) : -1;
    return l >= 0 ? r->link_pose(l) : transform::Identity();
}

const robot_model* world::robot_model_of(const std::string& robot) const {
    const auto* r = impl_->find(robot);
    return r ? &r->model() : nullptr;
}

double world::ode_seconds() const { return impl_->ph.ode_seconds(); }

std::vector<world_event>& world::events() { return impl_->events; }

void world::visuals(std::vector<visual>& out) const {
    out.clear();
    for (const auto& r : impl_->robots) {
        const auto& m = r->model();
        for (std::size_t l = 0; l < m.links.size(); ++l) {
            const transform link = r->link_pose(static_cast<int>(l));
            for (const auto& v : m.links[l].visuals) out.push_back({&v, link * v.origin, v.rgba, false, nullptr});
        }
    }
    for (const auto& o : impl_->objects) o->visuals(impl_->now, out);
}

}  // namespace neuroloop::world
