// The `motor:` section of a scenario → motor program specs. Format: scenes/README.md.

#include <fmt/format.h>

#include "neuroloop/scenario/motion_file.hpp"
#include "sections.hpp"

namespace neuroloop::scenario {

namespace {

std::vector<motor::script_entry> read_script(const yaml_value& v) {
    std::vector<motor::script_entry> out;
    double last = 0;
    for (const auto& e : v.items()) {
        motor::script_entry s;
        s.loc = e.loc();
        s.at_s = read_script_time(e, last);
        s.play = e.string("play", "");
        if (auto set = e.get("set"))
            for (const auto& [input, value] : set->entries()) s.set.emplace_back(input, value.as_number());
        if (s.play.empty() && s.set.empty()) e.fail("an entry that does nothing", "play: <sequence> or set: {input: value}");
        e.finish();
        out.push_back(s);
    }
    return out;
}

// gait, gait_settings and head_scan: of a cpg program itself, or of one entry of its gaits
motor::gait_choice read_gait_choice(const yaml_value& v) {
    motor::gait_choice c;
    c.loc = v.loc();
    if (auto g = v.get("gait")) {
        c.preset = g->as_string();
        c.loc = g->loc();
    }
    if (auto g = v.get("gait_settings")) {
        c.settings_loc = g->loc();
        for (const auto& [key, value] : g->entries()) c.settings.emplace_back(key, value.as_number());
    }
    if (auto h = v.get("head_scan")) {
        motor::head_scan_params hs;
        hs.amplitude_rad = h->number("amplitude_deg", hs.amplitude_rad * 180 / M_PI, 0, 180) * M_PI / 180;
        hs.frequency_hz = h->number("frequency_hz", hs.frequency_hz, 0, 100);
        hs.phase_rad = h->number("phase_deg", 0, -360, 360) * M_PI / 180;
        h->finish();
        c.head_scan = hs;
    }
    return c;
}

}  // namespace

motor::program_spec read_motor_program(const yaml_value& v, const std::string& file) {
    motor::program_spec p;
    p.loc = v.loc();
    p.name = v.at("name").as_string();
    // the kind first: it decides which keys may follow
    const auto kind = v.at("kind");
    p.kind = kind.as_string();
    p.kind_loc = kind.loc();
    kind.as_choice({"motion", "cpg"}, "motor program kind");
    const auto robot = v.at("robot");
    p.robot = robot.as_string();
    p.robot_loc = robot.loc();
    if (auto script = v.get("script")) p.script = read_script(*script);
    if (p.kind == "motion") {
        const auto f = v.at("file");
        p.motions_file = f.as_input_file(file, "motor file", core::max_text_bytes);
        p.motions = read_motion_file(p.motions_file);
        p.initial = v.string("initial", "");
    } else if (p.kind == "cpg") {
        if (auto gaits = v.get("gaits")) {
            if (v.get("gait") || v.get("gait_settings") || v.get("head_scan"))
                gaits->fail("both gaits and a single gait", "either gaits: [{gait, gait_settings, head_scan}, …] or gait:, gait_settings:, head_scan:");
            for (const auto& g : gaits->items()) {
                p.gaits.push_back(read_gait_choice(g));
                g.finish();
            }
            if (p.gaits.empty()) gaits->fail("no gaits", "a list of at least one {gait: slithering|rolling, …}");
        } else {
            p.gaits.push_back(read_gait_choice(v));
        }
        if (auto d = v.get("direction")) {
            p.head_first = d->as_choice({"head_first", "tail_first"}, "direction") == 0;
        }
        p.joint_prefix = v.string("joint_prefix", p.joint_prefix);
        p.a_per_s = v.number("convergence_per_s", p.a_per_s, 1e-3, 1e4);
        p.mu_per_s = v.number("coupling_per_s", p.mu_per_s, 0, 1e4);
    }
    v.finish();
    return p;
}

}  // namespace neuroloop::scenario
