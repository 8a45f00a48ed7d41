// The scripted actor: a human figure of boxes, cylinders and balls that walks, raises and swings
// a bat, squats and offers a bone, following its script. Each action starts when its entry does
// (at its time, or once its `when` holds: script_timeline.hpp) from the pose the figure has then
// and eases into its end pose over its duration, so a script can interrupt one action with the
// next. It always faces look_at_m (the robot). It is drawn and publishes its state; it does not
// collide.
//   world.<name>.pos.x / .y   where it stands (m)
//   world.<name>.bat          arm raise with the bat held, 0 (down) … 1 (bat overhead)
//   world.<name>.bone         0 … 1 as the bone is offered
//   world.<name>.squat        0 (standing) … 1 (squatting)
//   world.<name>.reward       in the step of a `pet` or `say`, its reward (pet: 1, say: 0 unless
//                             given, e.g. {do: say, text: good dog, reward: 1}); 0 otherwise
#include <cmath>
#include <functional>
#include <optional>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"
#include "object_settings.hpp"
#include "scene_object.hpp"
#include "script_timeline.hpp"

namespace neuroloop::world {

namespace {

struct pose_state {
    double x = 0, y = 0, squat = 0, arm = 0, offer = 0;
    bool bat = false, bone = false;
};

// an action of the script as read: what it changes of the pose it starts from
struct action {
    std::string name, detail;
    double duration_s = 0, swing_hz = 0, swing_rad = 0, reward = 0;  // swing_hz > 0: an arm swings about its pose
    bool swing_left = false;
    double speed_mps = 0, back_m = 0;  // > 0 for walk_to and step_back, which walks back_m away
    std::optional<Eigen::Vector2d> walk_to;
    std::optional<bool> bat, bone;
    std::optional<double> arm, offer, squat;
};

struct segment {
    double at_s = 0, duration_s = 0, swing_hz = 0;
    double swing_rad = 0, reward = 0;
    bool swing_left = false;
    std::string action, detail;
    pose_state from, to;
};

double ease(double u) { return u <= 0 ? 0 : u >= 1 ? 1 : u * u * (3 - 2 * u); }

shape make_shape(shape_kind k, Eigen::Vector3d size) {
    shape s;
    s.kind = k;
    s.size = size;
    return s;
}

transform at(const Eigen::Vector3d& p, double pitch = 0, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitY()) {
    transform t = transform::Identity();
    t.translation() = p;
    t.linear() = Eigen::AngleAxisd(pitch, axis).toRotationMatrix();
    return t;
}

class actor final : public scene_object {
public:
    actor(const object_spec& s, core::signal_bus& bus, core::signal_bus::component who)
        : name_(s.name), who_(who), timeline_(s.script, "actor." + s.name) {
        core::settings_reader r(s.settings, s.name);
        const Eigen::Vector3d start = vector3_setting(r, "xyz_m", "3 0 0");
        const Eigen::Vector3d look = vector3_setting(r, "look_at_m", "0 0 0");
        r.finish();
        look_ = look.head<2>();
        pose_state p;
        p.x = start.x(), p.y = start.y();
        segment initial_pose;
        initial_pose.from = initial_pose.to = p;
        segments_.reserve(s.script.size() + 1);  // started during the trial, where the step allocates nothing
        segments_.push_back(initial_pose);
        for (const auto& a : s.script) actions_.push_back(read(a));
        const std::string base = fmt::format("world.{}.", s.name);
        const std::pair<const char*, double> initial[] = {{"pos.x", p.x}, {"pos.y", p.y}, {"bat", 0}, {"bone", 0}, {"squat", 0}, {"reward", 0}};
        for (const auto& [q, v] : initial) channels_.push_back(bus.declare_output(base + q, who, v));
    }

    void connect(core::signal_bus& bus) override { timeline_.connect(bus, who_, fmt::format("{}.script", name_)); }

    void publish(core::tick t, core::signal_bus& bus, std::vector<world_event>& events) override {
        const double ts = core::to_s(t);
        double reward = 0;
        timeline_.advance(ts, bus, events, [&](std::size_t i, double at_s) {
            const segment& s = segments_.emplace_back(begin(actions_[i], at_s));
            events.push_back({1000 * s.at_s, "actor." + name_, s.action, s.detail});
            reward += s.reward;
        });
        const pose_state p = state(ts);
        const double values[] = {p.x, p.y, p.bat ? p.arm : 0, p.bone ? p.offer : 0, p.squat, reward};
        for (std::size_t i = 0; i < channels_.size(); ++i) bus.write(channels_[i], values[i]);
    }

    void visuals(core::tick t, std::vector<visual>& out) const override {
        const pose_state p = state(core::to_s(t));
        transform body = at({p.x, p.y, 0}, std::atan2(look_.y() - p.y, look_.x() - p.x), Eigen::Vector3d::UnitZ());
        const double knee = p.squat * 65 * M_PI / 180, hip = 2 * leg_ * std::cos(knee);
        for (double side : {-1.0, 1.0}) {  // legs: thighs forward, shins back, feet on the ground
            const double y = side * 0.1;
            const Eigen::Vector3d hip_at(0, y, hip), knee_at(leg_ * std::sin(knee), y, leg_ * std::cos(knee));
            out.push_back({&limb_, body * at((hip_at + knee_at) / 2, -knee), trousers_});
            out.push_back({&limb_, body * at(knee_at / 2 + Eigen::Vector3d(0, y / 2, 0), knee), trousers_});
        }
        const double lean = p.squat * 0.35;
        const transform torso = body * at({0, 0, hip}, lean) * at({0, 0, 0.3});
        out.push_back({&torso_, torso, shirt_});
        out.push_back({&head_, torso * at({0, 0, 0.42}), skin_});
        // arms hang from the shoulders and rotate forward and up about y: 0 down, π up
        const double swing = swing_angle(core::to_s(t));
        const bool left_swings = current(core::to_s(t)).swing_left;
        const double right = p.arm * M_PI + (left_swings ? 0 : swing), left = p.offer * M_PI / 2 + (left_swings ? swing : 0);
        for (const auto& [y, angle] : {std::pair{-0.25, right}, std::pair{0.25, left}}) {
            const transform shoulder = torso * at({0, y, 0.27}, -angle);
            out.push_back({&arm_, shoulder * at({0, 0, -0.32}), shirt_});
            const transform hand = shoulder * at({0, 0, -0.66});
            out.push_back({&hand_, hand, skin_});
            if (y < 0 && p.bat) out.push_back({&bat_, hand * at({0, 0, -0.35}), bat_colour_});
            if (y > 0 && p.bone) {
                const transform bone = hand * at({0, 0, -0.04}, M_PI / 2, Eigen::Vector3d::UnitX());
                out.push_back({&bone_, bone, bone_colour_});
                for (double e : {-0.17, 0.17}) out.push_back({&knob_, bone * at({0, 0, e}), bone_colour_});
            }
        }
    }

private:
    action read(const timed_action& a) const {
        const std::vector<std::string> actions{"walk_to", "step_back",  "raise_bat",     "swing_bat", "lower_bat", "drop_bat", "squat",
                                               "stand_up", "offer_bone", "wave_bone", "withdraw_bone", "pet",       "say",      "wait"};
        core::settings_reader r(a.settings, fmt::format("{}.script", name_));
        action s;
        s.name = a.action;
        s.duration_s = r.number("duration_s", 0.6, 0, 1e6);
        if (a.action == "walk_to" || a.action == "step_back") {
            s.speed_mps = r.number("speed_mps", a.action == "walk_to" ? 1.0 : 0.7, 1e-3, 100);
            if (a.action == "walk_to") {
                const double x = r.number("x_m", -1e4, 1e4);
                s.walk_to = Eigen::Vector2d(x, r.number("y_m", -1e4, 1e4));
            } else {
                s.back_m = r.number("distance_m", 0.5, 0, 1e4);
            }
        } else if (a.action == "raise_bat") {
            s.bat = true, s.arm = 1;
        } else if (a.action == "swing_bat") {
            s.bat = true, s.arm = 1;
            s.duration_s = r.number("duration_s", 2, 0, 1e6);
            s.swing_hz = r.number("frequency_hz", 1.5, 0.01, 20);
            s.swing_rad = 0.6;  // a downward chop and back
        } else if (a.action == "wave_bone") {
            s.bone = true, s.offer = 1;
            s.duration_s = r.number("duration_s", 2, 0, 1e6);
            s.swing_hz = r.number("frequency_hz", 1.5, 0.01, 20);
            s.swing_rad = 0.25;  // the bone bobs up and down, held out
            s.swing_left = true;
        } else if (a.action == "lower_bat") {
            s.arm = 0;
        } else if (a.action == "drop_bat") {
            s.bat = false, s.arm = 0, s.duration_s = 0;
        } else if (a.action == "squat" || a.action == "stand_up") {
            s.squat = a.action == "squat" ? 1 : 0;
            s.duration_s = r.number("duration_s", 0.8, 0, 1e6);
        } else if (a.action == "offer_bone") {
            s.bone = true, s.offer = 1;
        } else if (a.action == "withdraw_bone") {
            s.offer = 0;
        } else if (a.action == "pet" || a.action == "say" || a.action == "wait") {
            s.detail = r.text(a.action == "say" ? "text" : "what", a.action == "say" ? "good dog" : "");
            if (a.action != "wait") s.reward = r.number("reward", a.action == "pet" ? 1 : 0, -1e6, 1e6);
            s.duration_s = 0;
        } else {
            throw core::input_error(a.loc, fmt::format("{}: unknown action '{}'{}", name_, a.action, core::did_you_mean(a.action, actions)), core::one_of(actions));
        }
        r.finish();
        return s;
    }

    // the segment of an action that starts at at_s, from the pose the actor has then
    segment begin(const action& a, double at_s) const {
        segment s;
        s.at_s = at_s, s.action = a.name, s.detail = a.detail;
        s.duration_s = a.duration_s, s.swing_hz = a.swing_hz, s.swing_rad = a.swing_rad, s.swing_left = a.swing_left, s.reward = a.reward;
        s.from = state(at_s);
        s.to = s.from;
        if (a.speed_mps > 0) {  // walk_to or step_back
            Eigen::Vector2d to = a.walk_to.value_or(Eigen::Vector2d(s.from.x, s.from.y));
            if (!a.walk_to) to += (Eigen::Vector2d(s.from.x, s.from.y) - look_).normalized() * a.back_m;
            s.to.x = to.x(), s.to.y = to.y();
            s.duration_s = std::hypot(s.to.x - s.from.x, s.to.y - s.from.y) / a.speed_mps;
            s.detail = fmt::format("to {:.2f} {:.2f}", s.to.x, s.to.y);
        }
        if (a.bat) s.to.bat = *a.bat;
        if (a.bone) s.to.bone = *a.bone;
        if (a.arm) s.to.arm = *a.arm;
        if (a.offer) s.to.offer = *a.offer;
        if (a.squat) s.to.squat = *a.squat;
        return s;
    }

    const segment& current(double t) const {
        std::size_t i = 0;
        while (i + 1 < segments_.size() && segments_[i + 1].at_s <= t + 1e-9) ++i;
        return segments_[i];
    }

    pose_state state(double t) const {
        const segment& s = current(t);
        const double u = s.duration_s > 0 ? ease((t - s.at_s) / s.duration_s) : 1;
        pose_state p = s.to;
        const auto mix = [u](double a, double b) { return a + (b - a) * u; };
        p.x = mix(s.from.x, s.to.x), p.y = mix(s.from.y, s.to.y), p.squat = mix(s.from.squat, s.to.squat);
        p.arm = mix(s.from.arm, s.to.arm), p.offer = mix(s.from.offer, s.to.offer);
        p.bat = s.to.bat || (s.from.bat && u < 1), p.bone = s.to.bone || (s.from.bone && u < 1);
        if (s.to.bat && !s.from.bat) p.bat = true;
        if (s.action == "withdraw_bone") p.bone = u < 1;
        return p;
    }

    double swing_angle(double t) const {
        const segment& s = current(t);
        if (s.swing_hz <= 0 || t > s.at_s + s.duration_s) return 0;
        return s.swing_rad * std::sin(2 * M_PI * s.swing_hz * (t - s.at_s));
    }

    std::string name_;
    core::signal_bus::component who_;
    Eigen::Vector2d look_;
    script_timeline timeline_;
    std::vector<action> actions_;    // the script's, in its order
    std::vector<segment> segments_;  // those started, in order
    std::vector<std::size_t> channels_;
    const double leg_ = 0.45;
    const shape limb_ = make_shape(shape_kind::box, {0.12, 0.12, 0.45}), torso_ = make_shape(shape_kind::box, {0.24, 0.4, 0.6}),
                head_ = make_shape(shape_kind::sphere, {0.11, 0, 0}), arm_ = make_shape(shape_kind::box, {0.09, 0.09, 0.62}),
                hand_ = make_shape(shape_kind::sphere, {0.05, 0, 0}), bat_ = make_shape(shape_kind::cylinder, {0.03, 0.8, 0}),
                bone_ = make_shape(shape_kind::cylinder, {0.025, 0.34, 0}), knob_ = make_shape(shape_kind::sphere, {0.045, 0, 0});
    const std::array<float, 4> skin_{0.9f, 0.75f, 0.62f, 1}, shirt_{0.2f, 0.3f, 0.7f, 1}, trousers_{0.2f, 0.2f, 0.25f, 1},
        bat_colour_{0.55f, 0.35f, 0.15f, 1}, bone_colour_{0.95f, 0.93f, 0.85f, 1};
};

}  // namespace

std::unique_ptr<scene_object> make_actor(const object_spec& s, object_context& c) { return std::make_unique<actor>(s, c.bus, c.who); }

}  // namespace neuroloop::world
