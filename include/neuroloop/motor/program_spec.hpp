#pragma once
// A motor program as the scene declares it: spec only (program.hpp says what each kind does).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "neuroloop/core/error.hpp"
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

}  // namespace neuroloop::motor
