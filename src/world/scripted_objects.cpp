// Scripted objects: state as a function of time, published on the bus.
//   oscillator  world.<name>.pos.<axis> = offset_m + amplitude_m · sin(2π frequency_hz t + phase_deg)
//   blinker     world.<name>.on = 1 during the first duty fraction of each period of 1/frequency_hz
#include <cmath>

#include <fmt/format.h>

#include "scene_object.hpp"

namespace neuroloop::world {

namespace {

class oscillator final : public scene_object {
public:
    oscillator(const object_spec& s, core::signal_bus& bus) {
        core::settings_reader r(s.settings, s.name);
        amplitude_ = r.number("amplitude_m", 0.1, -1e6, 1e6);
        frequency_ = r.number("frequency_hz", 0.2, 0, 1e6);
        phase_ = r.number("phase_deg", 0, -360, 360) * M_PI / 180;
        offset_ = r.number("offset_m", 0, -1e6, 1e6);
        const std::string axis = r.text("axis", "x");
        if (axis != "x" && axis != "y" && axis != "z")
            throw core::input_error(r.loc("axis"), fmt::format("{}.axis: got '{}'", s.name, axis), "'x', 'y' or 'z'");
        r.finish();
        channel_ = bus.declare(fmt::format("world.{}.pos.{}", s.name, axis), offset_ + amplitude_ * std::sin(phase_));
    }
    void publish(core::tick t, core::signal_bus& bus) const override {
        bus.write(channel_, offset_ + amplitude_ * std::sin(2 * M_PI * frequency_ * core::to_s(t) + phase_));
    }

private:
    double amplitude_, frequency_, phase_, offset_;
    std::size_t channel_;
};

class blinker final : public scene_object {
public:
    blinker(const object_spec& s, core::signal_bus& bus) {
        core::settings_reader r(s.settings, s.name);
        const double f = r.number("frequency_hz", 1e-6, 1e6);
        const double duty = r.number("duty", 0.5, 0, 1);
        r.finish();
        period_ = std::max<core::tick>(1, static_cast<core::tick>(std::llround(core::ticks_per_s / f)));
        on_ = static_cast<core::tick>(std::llround(static_cast<double>(period_) * duty));
        channel_ = bus.declare(fmt::format("world.{}.on", s.name), on_ > 0 ? 1 : 0);
    }
    void publish(core::tick t, core::signal_bus& bus) const override { bus.write(channel_, t % period_ < on_ ? 1.0 : 0.0); }

private:
    core::tick period_, on_;
    std::size_t channel_;
};

}  // namespace

std::unique_ptr<scene_object> make_oscillator(const object_spec& s, object_context& c) { return std::make_unique<oscillator>(s, c.bus); }
std::unique_ptr<scene_object> make_blinker(const object_spec& s, object_context& c) { return std::make_unique<blinker>(s, c.bus); }

}  // namespace neuroloop::world
