#pragma once
// Scenario and brain files (YAML) → the spec types of the modules. No module below this one sees
// YAML. Formats: scenes/README.md and brains/README.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "neuroloop/brain/brain_spec.hpp"
#include "neuroloop/core/ticks.hpp"
#include "neuroloop/loop/sensor_spec.hpp"
#include "neuroloop/loop/transfer_function_spec.hpp"
#include "neuroloop/motor/program_spec.hpp"
#include "neuroloop/render/camera.hpp"
#include "neuroloop/world/world_spec.hpp"

namespace neuroloop::scenario {

/// The scene's `ros2:` section: its sensors and motors as ROS 2 topics (src/loop/ros2_bridge.hpp).
struct ros2_spec {
    std::uint32_t domain_id = 0;  ///< ROS_DOMAIN_ID
    std::string ns;               ///< "" or "/name": what the robots' topics are put under
    double rate_hz = 50;          ///< how often each topic is published, in simulated time
    /// signals published as std_msgs/Float64, each on /<its name with . as />, with where each is named
    std::vector<std::pair<std::string, core::source_loc>> signals;
    core::source_loc loc;
};

struct scenario_spec {
    std::string file;   ///< as given
    /// the scene as read, when that is not the file's content (given as text, or with
    /// overrides); provenance records this instead of the file
    std::string text;
    std::string name;   ///< `name:` or the file's stem
    brain::brain_spec brain;
    std::vector<std::string> brain_files;  ///< what `brain:` names, one file or a list, read into `brain`
    world::world_spec world;
    std::vector<loop::transfer_function_spec> transfer_functions;
    std::vector<motor::program_spec> motor;
    double duration_s = 1;
    std::uint64_t seed = 1;
    core::tick step = 1000;  ///< loop step Δ
    core::source_loc step_loc;
    std::vector<render::camera_spec> cameras;
    std::vector<loop::sensor_spec> sensors;
    bool video = true;
    /// the scene's figure: a figure_kinds() name, drawn by tools/plot_run.py into the run
    /// directory after the trial; empty: none
    std::string figure;
    std::string video_camera, video_inset;  ///< the observer filmed, the robot eye inset ("" : defaults)
    core::source_loc video_loc;
    std::optional<core::tick> trace_interval;  ///< overrides the brain file's trace_interval_ms
    core::source_loc trace_interval_loc;
    /// the signals traces.csv records, as glob patterns (`world.dog.*`) with where each was
    /// written; nullopt: every signal
    std::optional<std::vector<std::pair<std::string, core::source_loc>>> trace_signals;
    std::optional<ros2_spec> ros2;
};

/// Reads a scenario and the brain file it names; throws core::input_error with file:line:col.
scenario_spec read_scenario(const std::string& file);

/// Reads a scenario with `overrides` applied: a YAML map whose keys replace the scene's, where a
/// dotted key ("world.physics.erp") names a key inside maps. Errors in an overridden value name
/// the file and the key, without a line.
scenario_spec read_scenario(const std::string& file, const std::string& overrides);

/// Reads a scenario given as YAML text, as if it were `file`: paths in it resolve against that
/// file's folder, and errors name it with the text's line and column.
scenario_spec read_scenario_text(const std::string& text, const std::string& file);

/// Reads a brain file; throws core::input_error with file:line:col.
brain::brain_spec read_brain_file(const std::string& file);

/// Reads a scene's brain files into one brain, each file's parts beside the others' (names must
/// stay unique across them; dt_ms and trace_interval_ms must agree); throws core::input_error.
brain::brain_spec read_brain_files(const std::vector<std::string>& files);

}  // namespace neuroloop::scenario
