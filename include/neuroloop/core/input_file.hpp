#pragma once
// Every file a scene names (scene, brain, channel library, motor file, URDF, mesh, image, video)
// is checked here before anything opens it: a directory, FIFO or device, a name too long for the
// system, or a file too large to be an input is a located input error, never a blocked open(),
// an endless read of /dev/zero or an uncaught filesystem exception.
#include <cstdint>
#include <string>

#include "neuroloop/core/error.hpp"

namespace neuroloop::core {

/// Largest text input (YAML, URDF) read whole: far above any real scene or robot, far below memory.
inline constexpr std::uintmax_t max_text_bytes = std::uintmax_t{64} << 20;
/// Largest binary input (mesh, image, video file).
inline constexpr std::uintmax_t max_binary_bytes = std::uintmax_t{4} << 30;

/// Throws input_error at `loc` unless `path` is an existing regular file of at most `max_bytes`;
/// `what` names the file's role in the message ("brain file", "mesh"). Never opens the path.
void require_regular_file(const std::string& path, const source_loc& loc, const std::string& what,
                          std::uintmax_t max_bytes = max_binary_bytes);

/// The whole content of the regular file `path`, after require_regular_file.
std::string read_input_file(const std::string& path, const source_loc& loc, const std::string& what,
                            std::uintmax_t max_bytes = max_text_bytes);

}  // namespace neuroloop::core
