#pragma once
// The wiring a signal bus was built with, for people: the table `check --wiring` prints and the
// warnings for outputs that a scene names but nothing reads.
#include <string>
#include <vector>

#include "neuroloop/core/signal_bus.hpp"

namespace neuroloop::core {

/// One line per channel, in declaration order, as aligned columns: channel, writer (— for
/// none: the channel keeps its initial value), readers (comma-separated, — for none) and the
/// writer's rate (— when not known).
std::string wiring_table(const signal_bus& bus);

/// `file:line:col: warning: …` for each output the scene names that no component reads.
/// Outputs claimed together at one place (a sensor's) are one warning, and only when none of
/// them is read: a sensor whose every output is ignored is a mistake, one of six unused is not.
/// Outputs named by no scene entry (a robot's encoders, IMU and pose) are never reported.
std::vector<std::string> unread_outputs(const signal_bus& bus);

}  // namespace neuroloop::core
