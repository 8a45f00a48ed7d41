#include "neuroloop/core/ticks.hpp"

#include <cmath>

#include <fmt/format.h>

namespace neuroloop::core {

tick ticks_from_ms(double ms, const source_loc& loc, const char* what) {
    const double t = ms * static_cast<double>(ticks_per_ms);
    const double whole = std::round(t);
    if (!(ms > 0) || std::abs(t - whole) > 1e-6 * std::max(1.0, whole))
        throw input_error(loc, fmt::format("{} must be a positive whole number of microseconds (got {} ms)", what, ms),
                          "a positive multiple of 0.001 ms");
    return static_cast<tick>(whole);
}

}  // namespace neuroloop::core
