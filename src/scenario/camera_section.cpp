// The `cameras:` and `video:` sections of a scenario. Format: scenes/README.md.
#include <fmt/format.h>

#include "sections.hpp"

namespace neuroloop::scenario {

render::camera_spec read_camera(const yaml_value& v) {
    render::camera_spec c;
    c.loc = v.loc();
    c.name = v.at("name").as_string();
    if (auto robot = v.get("robot")) {
        c.robot = robot->as_string();
        c.robot_loc = robot->loc();
        c.link = v.at("link").as_string();
        if (auto rpy = v.get("rpy_deg")) {
            c.rpy_rad = rpy->as_triple();
            for (auto& a : c.rpy_rad) a *= M_PI / 180;
        }
    } else {
        if (auto xyz = v.get("xyz_m")) c.xyz_m = xyz->as_triple();
        if (auto look = v.get("look_at_m")) c.look_at_m = look->as_triple();
        if (auto follow = v.get("follow")) c.follow = follow->as_string();
        c.follow_lag_s = v.number("follow_lag_s", c.follow_lag_s, 0, 60);
    }
    c.width = static_cast<int>(v.number("width", c.width, 8, 8192));
    c.height = static_cast<int>(v.number("height", c.height, 8, 8192));
    c.hfov_deg = v.number("fov_deg", c.hfov_deg, 1, 170);
    const auto rate = v.get("rate_hz");
    c.rate_loc = rate ? rate->loc() : v.loc();
    if (rate) c.rate_hz = rate->as_number(1e-3, 1e6);
    if (v.has("floor")) c.floor = v.at("floor").as_bool();
    if (auto source = v.get("source")) {
        c.source = source->as_string();
        c.source_loc = source->loc();
    }
    v.finish();
    return c;
}

void read_video(const yaml_value& v, scenario_spec& s) {
    if (v.is_scalar()) {
        s.video = v.as_bool();
        return;
    }
    s.video = v.has("enabled") ? v.at("enabled").as_bool() : true;
    s.video_camera = v.string("camera", "");
    s.video_inset = v.string("inset", "");
    s.video_loc = v.loc();
    v.finish();
}

}  // namespace neuroloop::scenario
