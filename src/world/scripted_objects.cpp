// Scripted objects: state as a function of time, published on the bus and, when given a size,
// drawn.
//   oscillator  world.<name>.pos.<axis> = offset_m + amplitude_m · sin(2π frequency_hz t + phase_deg);
//               with radius_m, a ball centred at xyz_m whose <axis> coordinate moves so (a target);
//               frequencies_hz "f1 f2 …" with cycles_each n plays n whole cycles of each in turn
//               (the last one then goes on), and world.<name>.frequency_hz says which
//   blinker     world.<name>.on = 1 during the first duty fraction of each period of 1/frequency_hz;
//               with radius_m, an LED at xyz_m that glows while on; with switch_every_s, it is
//               enabled or not at random (p = 1/2, from the scenario seed) for each such interval,
//               and world.<name>.enabled says which; world.<name>.pos.x/.y/.z is where it stands
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "neuroloop/core/rng.hpp"

#include "object_settings.hpp"
#include "scene_object.hpp"

namespace neuroloop::world {

namespace {

/// A ball of radius_m and colour, if the object has a radius.
shape ball(core::settings_reader& r, const char* colour, std::array<float, 4>& rgba) {
    shape s;
    s.kind = shape_kind::sphere;
    s.size.x() = r.number("radius_m", 0, 0, 100);
    rgba = colour_setting(r, "colour", colour);
    return s;
}

class oscillator final : public scene_object {
public:
    oscillator(const object_spec& s, core::signal_bus& bus, core::signal_bus::component who) {
        core::settings_reader r(s.settings, s.name);
        amplitude_ = r.number("amplitude_m", 0.1, -1e6, 1e6);
        const double f = r.number("frequency_hz", 0.2, 0, 1e6);
        const std::string list = r.text("frequencies_hz", "");
        const double cycles = r.number("cycles_each", 1, 1e-3, 1e9);
        std::istringstream in(list);
        for (double fk; in >> fk;) {
            if (!(fk > 0)) throw core::input_error(r.loc("frequencies_hz"), fmt::format("{}.frequencies_hz: {} is not positive", s.name, fk), "frequencies above 0");
            segments_.push_back({segments_.empty() ? 0 : segments_.back().end_s, segments_.empty() ? cycles / fk : segments_.back().end_s + cycles / fk, fk});
        }
        if (!list.empty() && (segments_.empty() || !in.eof()))
            throw core::input_error(r.loc("frequencies_hz"), fmt::format("{}.frequencies_hz: got '{}'", s.name, list), "numbers separated by spaces");
        if (segments_.empty()) segments_.push_back({0, 1e300, f});
        segments_.back().end_s = 1e300;
        phase_ = r.number("phase_deg", 0, -360, 360) * M_PI / 180;
        offset_ = r.number("offset_m", 0, -1e6, 1e6);
        const std::string axis = r.text("axis", "x");
        if (axis != "x" && axis != "y" && axis != "z")
            throw core::input_error(r.loc("axis"), fmt::format("{}.axis: got '{}'", s.name, axis), "'x', 'y' or 'z'");
        axis_ = axis[0] - 'x';
        centre_ = vector3_setting(r, "xyz_m", "0 0 0");
        shape_ = ball(r, "0.1 0.8 0.1", rgba_);
        r.finish();
        channel_ = bus.declare_output(fmt::format("world.{}.pos.{}", s.name, axis), who, position(0));
        frequency_channel_ = bus.declare_output(fmt::format("world.{}.frequency_hz", s.name), who, segments_.front().frequency_hz);
    }
    void publish(core::tick t, core::signal_bus& bus, std::vector<world_event>&) override {
        bus.write(channel_, position(t));
        bus.write(frequency_channel_, segment(t).frequency_hz);
    }
    void visuals(core::tick t, std::vector<visual>& out) const override {
        if (shape_.size.x() <= 0) return;
        transform pose = transform::Identity();
        pose.translation() = centre_;
        pose.translation()[axis_] = position(t);
        out.push_back({&shape_, pose, rgba_, false, nullptr});
    }

private:
    struct span {
        double start_s, end_s, frequency_hz;
    };
    const span& segment(core::tick t) const {
        std::size_t k = 0;
        while (core::to_s(t) >= segments_[k].end_s) ++k;
        return segments_[k];
    }
    double position(core::tick t) const {
        const auto& sp = segment(t);
        return offset_ + amplitude_ * std::sin(2 * M_PI * sp.frequency_hz * (core::to_s(t) - sp.start_s) + phase_);
    }
    std::vector<span> segments_;
    double amplitude_, phase_, offset_;
    int axis_;
    Eigen::Vector3d centre_;
    shape shape_;
    std::array<float, 4> rgba_;
    std::size_t channel_, frequency_channel_;
};

class blinker final : public scene_object {
public:
    blinker(const object_spec& s, core::signal_bus& bus, core::signal_bus::component who, std::uint64_t seed) : name_(s.name), key_(core::stream_key(seed, "world." + s.name)) {
        core::settings_reader r(s.settings, s.name);
        const double f = r.number("frequency_hz", 1e-6, 1e6);
        const double duty = r.number("duty", 0.5, 0, 1);
        switch_every_ = static_cast<core::tick>(std::llround(core::ticks_per_s * r.number("switch_every_s", 0, 0, 1e6)));
        at_ = vector3_setting(r, "xyz_m", "0 0 0");
        shape_ = ball(r, "1 0.2 0.1", rgba_);
        r.finish();
        period_ = std::max<core::tick>(1, static_cast<core::tick>(std::llround(core::ticks_per_s / f)));
        on_ = static_cast<core::tick>(std::llround(static_cast<double>(period_) * duty));
        channel_ = bus.declare_output(fmt::format("world.{}.on", s.name), who, lit(0) ? 1 : 0);
        enabled_channel_ = bus.declare_output(fmt::format("world.{}.enabled", s.name), who, enabled(0) ? 1 : 0);
        for (int k = 0; k < 3; ++k) bus.declare_output(fmt::format("world.{}.pos.{}", s.name, "xyz"[k]), who, at_[k]);  // constant
    }
    void publish(core::tick t, core::signal_bus& bus, std::vector<world_event>& events) override {
        bus.write(channel_, lit(t) ? 1.0 : 0.0);
        const bool e = enabled(t);
        if (switch_every_ > 0 && e != was_enabled_) events.push_back({core::to_ms(t), "world." + name_, e ? "led_on" : "led_off", ""});
        was_enabled_ = e;
        bus.write(enabled_channel_, e ? 1.0 : 0.0);
    }
    void visuals(core::tick t, std::vector<visual>& out) const override {
        if (shape_.size.x() <= 0) return;
        transform pose = transform::Identity();
        pose.translation() = at_;
        const bool on = lit(t);
        const float dim = 0.15f;
        out.push_back({&shape_, pose, on ? rgba_ : std::array<float, 4>{rgba_[0] * dim, rgba_[1] * dim, rgba_[2] * dim, 1}, on, nullptr});
    }

private:
    bool enabled(core::tick t) const { return switch_every_ == 0 || core::counter_uniform(key_, static_cast<std::uint64_t>(t / switch_every_), 0) < 0.5; }
    bool lit(core::tick t) const { return enabled(t) && t % period_ < on_; }
    std::string name_;
    std::uint64_t key_;
    core::tick period_, on_, switch_every_ = 0;
    bool was_enabled_ = false;  // an event at the first enabled interval too
    Eigen::Vector3d at_;
    shape shape_;
    std::array<float, 4> rgba_;
    std::size_t channel_, enabled_channel_;
};

}  // namespace

std::unique_ptr<scene_object> make_oscillator(const object_spec& s, object_context& c) { return std::make_unique<oscillator>(s, c.bus, c.who); }
std::unique_ptr<scene_object> make_blinker(const object_spec& s, object_context& c) { return std::make_unique<blinker>(s, c.bus, c.who, c.seed); }

}  // namespace neuroloop::world
