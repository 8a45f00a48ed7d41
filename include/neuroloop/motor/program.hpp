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
#include "neuroloop/motor/program_spec.hpp"

namespace neuroloop::motor {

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
