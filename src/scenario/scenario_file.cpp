// scenes/<name>.yaml → scenario_spec. Paths resolve relative to the file that names them.
#include <algorithm>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"
#include "neuroloop/core/text.hpp"
#include "neuroloop/scenario/figures.hpp"
#include "neuroloop/scenario/scenario.hpp"
#include "sections.hpp"

namespace neuroloop::scenario {

namespace {
// Free-form settings hold text, and their lists (a position, population names) are written with
// spaces between items; a YAML list of scalars is read as that text, so both spellings work.
std::string joined_list(const yaml_value& list) {
    std::string text;
    for (const auto& item : list.items()) {
        const std::string s = item.as_string();
        if (s.empty() || s.find_first_of(" \t\n") != std::string::npos)
            item.fail(fmt::format("list item '{}' is empty or holds spaces", core::echo(s)), "a number or a name");
        text += (text.empty() ? "" : " ") + s;
    }
    return text;
}
}  // namespace

core::settings read_settings(const yaml_value& v, std::initializer_list<const char*> reserved) {
    core::settings s;
    s.loc = v.loc();
    for (const auto& [key, value] : v.entries()) {
        bool skip = false;
        for (const char* r : reserved) skip |= key == r;
        if (skip) continue;
        s[key] = {value.is_sequence() ? joined_list(value) : value.as_string(), value.loc()};
    }
    return s;
}

double read_script_time(const yaml_value& entry, double& last) {
    const auto at = entry.at("at_s");
    const double t = at.as_number(0, 1e7);
    if (t < last) at.fail(fmt::format("at_s {} comes before the previous entry's {}", t, last), "entries in time order");
    return last = t;
}

namespace {

loop::transfer_function_spec read_transfer_function(const yaml_value& v) {
    loop::transfer_function_spec t;
    t.loc = v.loc();
    t.name = v.at("name").as_string();
    const auto type = v.at("type");
    t.type = type.as_string();
    t.type_loc = type.loc();
    const auto rate = v.at("rate_hz");
    t.rate_hz = rate.as_number(1e-3, 1e6);
    t.rate_loc = rate.loc();
    t.settings = read_settings(v, {"name", "type", "rate_hz", "stages"});
    if (auto stages = v.get("stages")) {
        t.stages_loc = stages->loc();
        for (const auto& s : stages->items()) t.stages.push_back(read_settings(s, {}));
    }
    return t;
}

// traces are sampled once a loop step at most: an interval that is not a whole number of steps
// would be stretched to one without a word (0.01 ms recorded every 1 ms). The brain file's
// default (1 ms, not written) stands for "every step" when the step is longer.
void check_trace_interval(const scenario_spec& s) {
    const bool from_scene = s.trace_interval.has_value();
    const auto& record = s.brain.record;
    if (!from_scene && (s.brain.file.empty() || record.trace_interval_ms == brain::record_spec{}.trace_interval_ms)) return;
    const source_loc& loc = from_scene ? s.trace_interval_loc : record.loc;
    const core::tick interval = from_scene ? *s.trace_interval : core::ticks_from_ms(record.trace_interval_ms, loc, "trace_interval_ms");
    if (interval % s.step == 0) return;
    throw core::input_error(loc,
                            fmt::format("trace interval {} ms is {} the loop step {} ms", core::to_ms(interval),
                                        interval < s.step ? "finer than" : "not a multiple of", core::to_ms(s.step)),
                            "a multiple of step_ms");
}

scenario_spec read_root(const yaml_value& root, const std::string& file) {
    scenario_spec s;
    s.file = file;
    s.name = root.string("name", std::filesystem::path(file).stem().string());
    // the name becomes the default run directory runs/<name>-<time>: it must stay one plain word
    if (!core::is_plain_name(s.name)) {
        const auto name = root.get("name");
        const std::string what = fmt::format("'{}' cannot name a run directory", core::echo(s.name));
        const std::string expected = "a plain name: letters, digits, _ - . (not starting with a dot)";
        if (name) name->fail(what, expected);
        throw core::input_error({file}, "the scene's name is its file name: " + what, expected + ", given as name:");
    }
    // a scene without a brain runs the world alone (robot tests, motor programs, benchmarks); a
    // list joins several brain files into one brain; a map is the brain itself, or a PyNN script
    const auto brain = root.get("brain");
    if (brain && brain->is_map()) {
        if (const auto script = brain->get("pynn")) {
            if (brain->node().size() != 1) brain->fail("a PyNN brain takes no other keys", "brain: {pynn: script.py}");
            s.brain_files.push_back(script->as_input_file(file, "PyNN script", core::max_text_bytes));
        }
    } else if (brain) {
        if (brain->is_sequence() && brain->items().empty()) brain->fail("an empty list of brain files", "a brain file, or a list of them");
        for (const auto& b : brain->is_sequence() ? brain->items() : std::vector{*brain})
            s.brain_files.push_back(b.as_input_file(file, "brain file", core::max_text_bytes));
    }
    // a smaller (or the full) version of the brain for this scene, in place of the file's `scale`
    const auto brain_scale = root.get("brain_scale");
    if (brain_scale && !brain) brain_scale->fail("brain_scale without a brain", "a scene with brain:");
    const double scale = brain_scale ? brain_scale->as_number(1e-4, 1) : 0;
    s.duration_s = root.number("duration_s", 1, 1e-6, 1e7);
    s.seed = static_cast<std::uint64_t>(root.number("seed", 1, 0, 9.007199254740992e15));
    const auto step = root.get("step_ms");
    s.step_loc = step ? step->loc() : root.loc();
    s.step = core::ticks_from_ms(step ? step->as_number(0.001, 1000) : 1.0, s.step_loc, "step_ms");
    if (auto video = root.get("video")) read_video(*video, s);
    if (auto cameras = root.get("cameras"))
        for (const auto& c : cameras->named_items("camera")) s.cameras.push_back(read_camera(c));
    if (auto sensors = root.get("sensors"))
        for (const auto& v : sensors->named_items("sensor")) {
            loop::sensor_spec x;
            x.loc = v.loc();
            x.name = v.at("name").as_string();
            const auto kind = v.at("kind"), camera = v.at("camera");
            x.kind = kind.as_string(), x.kind_loc = kind.loc();
            x.camera = camera.as_string(), x.camera_loc = camera.loc();
            x.settings = read_settings(v, {"name", "kind", "camera"});
            for (auto& [key, value] : x.settings)
                if (key.ends_with("_file")) value.text = resolve_path(value.text, file);
            s.sensors.push_back(x);
        }
    if (const auto interval = root.get("trace_interval_ms")) {
        s.trace_interval_loc = interval->loc();
        s.trace_interval = core::ticks_from_ms(interval->as_number(0.001, 1e6), s.trace_interval_loc, "trace_interval_ms");
    }
    if (const auto traced = root.get("trace_signals")) {
        s.trace_signals.emplace();
        for (const auto& pattern : traced->items()) s.trace_signals->emplace_back(pattern.as_string(), pattern.loc());
    }
    if (const auto ros2 = root.get("ros2")) {
        // `ros2: true` for the defaults, or a map of them
        ros2_spec r;
        r.loc = ros2->loc();
        if (ros2->is_map()) {
            r.domain_id = static_cast<std::uint32_t>(ros2->number("domain_id", 0, 0, 232));
            r.ns = ros2->string("namespace", "");
            if (!r.ns.empty() && (r.ns.front() != '/' || r.ns.back() == '/' || r.ns.find_first_not_of("/abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") != std::string::npos))
                ros2->at("namespace").fail(fmt::format("'{}' is not a ROS 2 namespace", r.ns), "/name, of letters, digits, _ and /");
            r.rate_hz = ros2->number("rate_hz", r.rate_hz, 0.1, 1000);
            if (const auto signals = ros2->get("signals"))
                for (const auto& x : signals->items()) r.signals.emplace_back(x.as_string(), x.loc());
            ros2->finish();
        } else if (!ros2->as_bool()) {
            r.loc = {};
        }
        if (!r.loc.file.empty()) s.ros2 = r;
    }
    if (const auto figure = root.get("figure")) {
        // a kind by name, drawn by the project's own script: a scene never names a program to run
        s.figure = figure->as_string();
        const auto kinds = figure_kinds();
        if (std::find(kinds.begin(), kinds.end(), s.figure) == kinds.end())
            figure->fail(fmt::format("not a figure kind{}", core::did_you_mean(s.figure, kinds)), "a figure of tools/plot_run.py: " + core::one_of(kinds));
    }
    if (auto world = root.get("world"))
        s.world = read_world(*world, file, s.step);
    else
        s.world.physics.step = s.step;  // an empty world integrates nothing (see read_world)
    if (auto tfs = root.get("transfer_functions"))
        for (const auto& t : tfs->named_items("transfer function")) s.transfer_functions.push_back(read_transfer_function(t));
    if (auto motor = root.get("motor"))
        for (const auto& m : motor->named_items("motor program")) s.motor.push_back(read_motor_program(m, file));
    root.finish();
    if (brain && brain->is_map())
        s.brain = brain->has("pynn") ? read_pynn_brain(brain->at("pynn"), s.brain_files.at(0)) : read_brain(*brain);
    else if (!s.brain_files.empty())
        s.brain = read_brain_files(s.brain_files);
    if (brain_scale) {
        s.brain.scale = scale;
        s.brain.scale_loc = brain_scale->loc();
    }
    check_trace_interval(s);
    return s;
}

}  // namespace

scenario_spec read_scenario(const std::string& file) { return read_root(yaml_value::load_file(file, {file}, "scene file"), file); }

scenario_spec read_scenario(const std::string& file, const std::string& overrides) {
    const auto root = yaml_value::load_file(file, {file}, "scene file");
    apply_overrides(root.node(), overrides, file);
    auto s = read_root(root, file);
    YAML::Emitter out;
    out << root.node();
    s.text = std::string(out.c_str()) + "\n";
    return s;
}

scenario_spec read_scenario_text(const std::string& text, const std::string& file) {
    auto s = read_root(yaml_value::load_text(text, file), file);
    s.text = text;
    return s;
}

}  // namespace neuroloop::scenario
