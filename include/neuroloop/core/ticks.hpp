#pragma once
// Simulated time is an integer count of ticks (1 tick = 1 microsecond), never an accumulated float.
#include <cstdint>

#include "neuroloop/core/error.hpp"

namespace neuroloop::core {

using tick = std::int64_t;

inline constexpr tick ticks_per_ms = 1000;
inline constexpr tick ticks_per_s = 1000 * ticks_per_ms;

inline constexpr double to_ms(tick t) { return static_cast<double>(t) / static_cast<double>(ticks_per_ms); }
inline constexpr double to_s(tick t) { return static_cast<double>(t) / static_cast<double>(ticks_per_s); }

/// Converts a duration in ms to ticks; throws input_error at `loc` unless it is a whole, positive
/// number of microseconds.
tick ticks_from_ms(double ms, const source_loc& loc, const char* what);

}  // namespace neuroloop::core
