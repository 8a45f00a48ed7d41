#pragma once
// Motor files (YAML: named poses and key-framed sequences, angles in degrees) →
// motor::motion_file, angles in radians. Format: models/README.md, "Motor files".
#include <string>

#include "neuroloop/motor/motion.hpp"

namespace neuroloop::scenario {

/// Reads a motor file; throws core::input_error with file:line:col.
motor::motion_file read_motion_file(const std::string& file);

}  // namespace neuroloop::scenario
