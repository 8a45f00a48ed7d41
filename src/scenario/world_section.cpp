// The `world:` section of a scenario → world_spec. Format: scenes/README.md.
#include <fmt/format.h>

#include "sections.hpp"

namespace neuroloop::scenario {

namespace {

world::physics_spec read_physics(const yaml_value& v) {
    world::physics_spec p;
    const auto step = v.get("step_ms");
    p.step_loc = step ? step->loc() : v.loc();
    p.step = core::ticks_from_ms(step ? step->as_number(0.001, 100) : 0.5, p.step_loc, "physics step_ms");
    if (auto g = v.get("gravity_mps2")) p.gravity = g->as_triple();
    p.solver_iterations = static_cast<int>(v.number("solver_iterations", p.solver_iterations, 1, 10000));
    p.erp = v.number("erp", p.erp, 0, 1);
    p.cfm = v.number("cfm", p.cfm, 0, 1);
    p.friction = v.number("friction", p.friction, 0, 1e6);
    p.contact_erp = v.number("contact_erp", p.contact_erp, 0, 1);
    p.contact_cfm = v.number("contact_cfm", p.contact_cfm, 0, 1);
    p.max_speed_mps = v.number("max_speed_mps", p.max_speed_mps, 1e-3, 1e6);
    v.finish();
    return p;
}

world::joint_control read_control(const yaml_value& v, world::joint_control c) {
    if (auto type = v.get("type")) {
        constexpr world::control_kind kinds[] = {world::control_kind::position, world::control_kind::velocity, world::control_kind::passive};
        c.kind = kinds[type->as_choice({"position", "velocity", "passive"}, "control type")];
    }
    c.kp = v.number("kp", c.kp, 0, 1e6);
    c.ki = v.number("ki", c.ki, 0, 1e6);
    c.kd = v.number("kd", c.kd, 0, 1e6);
    c.max_effort = v.number("max_effort", c.max_effort, 0, 1e9);
    v.finish();
    return c;
}

world::robot_spec read_robot(const yaml_value& v, const std::string& file) {
    world::robot_spec r;
    r.loc = v.loc();
    r.name = v.at("name").as_string();
    // model: takes a URDF or an SDF file by its extension, or a URI; urdf: and sdf: are other
    // spellings of it
    std::optional<yaml_value> model;
    for (const char* key : {"model", "urdf", "sdf"})
        if (auto k = v.get(key)) {
            if (model) k->fail(fmt::format("a second model file ({})", key), "one of model, urdf or sdf: each takes a .urdf or .sdf file, a Gazebo model folder or a URI");
            model = k;
        }
    if (!model) model = v.at("model");
    const std::string named = model->as_string();
    // model://, package:// and file:// are resolved where the model is read, as ROS and Gazebo do
    r.urdf = named.find("://") != std::string::npos ? named : resolve_path(named, file);
    r.urdf_loc = model->loc();
    if (auto xyz = v.get("xyz_m")) r.xyz_m = xyz->as_triple();
    if (auto rpy = v.get("rpy_deg")) {
        r.rpy_rad = rpy->as_triple();
        for (auto& a : r.rpy_rad) a *= M_PI / 180;
    }
    if (auto init = v.get("initial_deg")) {
        r.initial_loc = init->loc();
        for (const auto& [joint, value] : init->entries()) r.initial_rad.emplace_back(joint, value.as_number(-1e4, 1e4) * M_PI / 180);
    }
    if (auto c = v.get("control")) r.default_control = read_control(*c, r.default_control);
    if (auto jc = v.get("joint_control")) {
        r.controls_loc = jc->loc();
        for (const auto& [joint, value] : jc->entries()) r.joint_controls.emplace_back(joint, read_control(value, r.default_control));
    }
    const auto rate = v.get("sensor_rate_hz");
    r.sensor_rate_loc = rate ? rate->loc() : v.loc();
    if (rate) r.sensor_rate_hz = rate->as_number(1e-3, 1e6);
    if (auto touch = v.get("touch")) {
        r.touch_loc = touch->loc();
        for (const auto& l : touch->items()) r.touch_links.push_back(l.as_string());
    }
    r.axial_friction = v.number("axial_friction", -1, 0, 1e6);
    if (auto vj = v.get("virtual_joints")) {
        r.virtual_loc = vj->loc();
        for (const auto& [name, coefficients] : vj->entries()) {
            world::virtual_joint j{name, {}};
            for (const auto& [joint, c] : coefficients.entries()) j.coefficients.emplace_back(joint, c.as_number(-1e6, 1e6));
            r.virtual_joints.push_back(j);
        }
    }
    if (v.has("self_collide")) r.self_collide = v.at("self_collide").as_bool();
    if (v.has("fixed_base")) r.fixed_base = v.at("fixed_base").as_bool();
    v.finish();
    return r;
}

// a script's times: at_s from t = 0 while the timeline is known, after_s from the previous
// entry's start; after an entry that waits (`when`), only after_s, as its start is not known
world::timed_action read_script_entry(const yaml_value& e, double& last, bool& waited) {
    world::timed_action a;
    a.loc = e.loc();
    a.action = e.at("do").as_string();
    const auto at = e.get("at_s"), after = e.get("after_s"), when = e.get("when");
    const std::string times = "at_s (from the start) or after_s (from the previous entry's start)";
    if (at && after) after->fail("an entry with both at_s and after_s", times);
    if (at && waited) at->fail("at_s after an entry that waits (when): when that one starts is not known", "after_s, from the previous entry's start");
    if (at) {
        a.at_s = read_script_time(e, last);
    } else if (after || when) {
        a.after = true;
        a.at_s = after ? after->as_number(0, 1e7) : 0;
        last += a.at_s;
    } else {
        e.fail("an entry without a time", times + ", or when");
    }
    if (when) {
        a.when = when->as_string(), a.when_loc = when->loc();
        waited = true;
        const auto timeout = e.get("timeout_s"), within = e.get("within_s");
        if (timeout && within) within->fail("an entry with both timeout_s and within_s", "timeout_s (then act anyway) or within_s (then skip it)");
        if (timeout) a.timeout_s = timeout->as_number(0, 1e7);
        if (within) a.within_s = within->as_number(0, 1e7);
    } else {
        for (const char* key : {"timeout_s", "within_s"})
            if (auto k = e.get(key)) k->fail(fmt::format("{} of an entry that does not wait", key), "when: a condition, with it");
    }
    a.settings = read_settings(e, {"at_s", "after_s", "do", "when", "timeout_s", "within_s"});
    return a;
}

std::vector<world::timed_action> read_script(const yaml_value& v) {
    std::vector<world::timed_action> out;
    double last = 0;
    bool waited = false;
    for (const auto& e : v.items()) out.push_back(read_script_entry(e, last, waited));
    return out;
}

}  // namespace

world::world_spec read_world(const yaml_value& v, const std::string& file, core::tick loop_step) {
    world::world_spec w;
    const auto physics = v.get("physics");
    if (physics) w.physics = read_physics(*physics);
    if (auto packages = v.get("package_path"))
        for (const auto& dir : packages->items()) w.package_path.push_back(resolve_path(dir.as_string(), file));
    if (auto robots = v.get("robots"))
        for (const auto& r : robots->named_items("robot")) {
            if (const auto external = r.get("external")) {
                world::external_robot_spec e{r.at("name").as_string(), {}, r.loc()};
                for (const auto& j : external->at("joints").items()) e.joints.push_back(j.as_string());
                if (e.joints.empty()) external->at("joints").fail("an external robot with no joints", "the joints it reports and takes commands for");
                external->finish();
                r.finish();
                w.external_robots.push_back(e);
                continue;
            }
            w.robots.push_back(read_robot(r, file));
        }
    if (auto objects = v.get("objects"))
        for (const auto& o : objects->named_items("object")) {
            world::object_spec os;
            os.loc = o.loc();
            os.name = o.at("name").as_string();
            const auto kind = o.at("kind");
            os.kind = kind.as_string();
            os.kind_loc = kind.loc();
            os.settings = read_settings(o, {"name", "kind", "script"});
            // a setting that names a file is resolved like every other path, against this file
            for (auto& [key, value] : os.settings)
                if (key == "file" || key.ends_with("_file")) value.text = resolve_path(value.text, file);
            if (auto script = o.get("script")) os.script = read_script(*script);
            w.objects.push_back(os);
        }
    v.finish();
    // without robots nothing is integrated: a physics step the scene did not write must not
    // clash with its loop step (a brain-only scene at step_ms 0.01 and the default 0.5 ms)
    if (w.robots.empty() && !(physics && physics->has("step_ms"))) w.physics.step = loop_step;
    return w;
}

}  // namespace neuroloop::scenario
