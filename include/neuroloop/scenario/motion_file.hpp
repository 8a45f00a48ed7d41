#pragma once
// Motor files (YAML: named poses and key-framed sequences, angles in degrees) →
// motor::motion_file, angles in radians. Format: models/README.md, "Motor files".
#include <string>

#include "neuroloop/motor/motion.hpp"

namespace neuroloop::scenario {

/// Reads a motor file, and the sound file it names; throws core::input_error with file:line:col.
motor::motion_file read_motion_file(const std::string& file);

/// Reads a sound file (named at `named_at`); throws core::input_error with file:line:col.
motor::sound_bank_spec read_sound_file(const std::string& file, const core::source_loc& named_at);

}  // namespace neuroloop::scenario
