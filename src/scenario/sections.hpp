#pragma once
// Readers of the scenario file's sections, one file each.
#include <initializer_list>
#include <string>

#include "neuroloop/core/settings.hpp"
#include "neuroloop/motor/program.hpp"
#include "neuroloop/render/camera.hpp"
#include "neuroloop/scenario/scenario.hpp"
#include "neuroloop/world/world_spec.hpp"
#include "yaml_value.hpp"

namespace neuroloop::scenario {

/// A map's scalar entries as free-form settings, except the keys the caller reads itself.
core::settings read_settings(const yaml_value& v, std::initializer_list<const char*> reserved);

/// A script entry's at_s, which must not come before the previous entry's (`last`, updated).
double read_script_time(const yaml_value& entry, double& last);

/// The `world:` section; `loop_step` is the scene's step_ms, which a world without robots and
/// without a physics step_ms of its own takes as its physics step.
world::world_spec read_world(const yaml_value& v, const std::string& file, core::tick loop_step);

motor::program_spec read_motor_program(const yaml_value& v, const std::string& file);

render::camera_spec read_camera(const yaml_value& v);
/// Replaces keys of a scene's root map by those of `overrides` (a YAML map; a dotted key names a
/// key inside maps). The values carry no position, as they are in no file; throws input_error.
void apply_overrides(YAML::Node root, const std::string& overrides, const std::string& file);

/// A brain given as a map: its keys as a brain file's (the whole brain in the scene).
brain::brain_spec read_brain(const yaml_value& root);

/// `brain: {pynn: script.py}`: the brain the PyNN script (found at `script`) builds, run through
/// pyNN.neuroloop's exporter in Python; the script's errors are located in it.
brain::brain_spec read_pynn_brain(const yaml_value& script_key, const std::string& script);

/// `video: false`, or `video: {camera, inset, enabled}`.
void read_video(const yaml_value& v, scenario_spec& s);

}  // namespace neuroloop::scenario
