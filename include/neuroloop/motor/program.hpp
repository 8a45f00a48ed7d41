#pragma once
// Motor programs: what turns a behaviour choice or a gait's parameters into joint commands,
// each loop step. A program reads its input channels `motor.<name>.<input>` (written by transfer
// functions or by its own script) and writes the robot's commands `cmd.<robot>.<joint>`.
//   motion  key-framed sequences from a motor file; input `sequence` (index in the file, -1 none),
//           and a trigger `play.<sequence>` per sequence (set it to 1 to play that one)
//   cpg     the chain CPG following a gait (eqs. 2–7 of seed 001); inputs `amplitude_scale` (1),
//           `bias_deg` (0, lateral: turns the snake), `frequency_scale` (1), `gait` (0: which of
//           its gaits, the CPG converging from one to the next)
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "neuroloop/core/signal_bus.hpp"
#include "neuroloop/motor/gait.hpp"
#include "neuroloop/motor/motion.hpp"

namespace neuroloop::motor {

/// At at_s, set inputs of the program (`set`) or, for motion programs, play a sequence.
struct script_entry {
    double at_s = 0;
    std::string play;
    std::vector<std::pair<std::string, double>> set;
    core::source_loc loc;
};

/// A gait a cpg program can follow: a preset, changes to its eq. 7 parameters and, optionally,
/// the head-scanning gait on top of it.
struct gait_choice {
    std::string preset = "slithering";  ///< a gait_presets() name
    core::source_loc loc;
    /// amplitude_odd_deg, amplitude_even_deg, offset_odd_deg, offset_even_deg, cycles_odd,
    /// cycles_even, w, omega_odd_rad_s, omega_even_rad_s, y, z, delta_deg
    std::vector<std::pair<std::string, double>> settings;
    core::source_loc settings_loc;
    std::optional<head_scan_params> head_scan;
};

struct program_spec {
    std::string name, kind, robot;
    core::source_loc loc, kind_loc, robot_loc;
    std::vector<script_entry> script;
    // motion
    motion_file motions;
    std::string motions_file;  ///< where they were read (for summary.json's provenance)
    std::string initial;  ///< sequence started at t = 0, or ""
    // cpg
    std::vector<gait_choice> gaits;  ///< input `gait` picks one by index (the first at t = 0)
    /// Eq. 7 as printed, with module 1 at the head, sends its wave from the tail to the head,
    /// which drives the snake tail first; head_first reverses the wave's time direction.
    bool head_first = true;
    std::string joint_prefix = "joint_";  ///< units are <prefix>1, <prefix>2, … in order
    double a_per_s = 10, mu_per_s = 5;
    std::optional<head_scan_params> head_scan;
};

/// Where a program reports what it did (sequence started, sound played) for events.csv.
using event_sink = std::function<void(std::string_view event, std::string_view detail)>;

class program {
public:
    virtual ~program() = default;
    /// Reads the published inputs at time t_s (the end of this step) and writes the commands.
    virtual void run(double t_s, core::signal_bus& bus, const event_sink& log) = 0;
};

/// Builds a program for a robot with the given movable joints, run at rate_hz (the loop's, as
/// `check --wiring` shows it); throws input_error.
std::unique_ptr<program> make_program(const program_spec& spec, const std::vector<std::string>& robot_joints, core::signal_bus& bus,
                                      std::optional<double> rate_hz = {});

std::vector<std::string> program_kinds();
/// Gaits a cpg program can follow ("slithering", "rolling").
std::vector<std::string> gait_presets();

}  // namespace neuroloop::motor
