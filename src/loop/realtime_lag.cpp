#include "realtime_lag.hpp"

#include <algorithm>
#include <cmath>

namespace neuroloop::loop {

void realtime_lag::add(double lag_ms) {
    lag_ms = std::max(0.0, lag_ms);
    ++count_[std::min<std::size_t>(bins - 1, static_cast<std::size_t>(lag_ms / bin_ms))];
    ++steps_;
    max_ms_ = std::max(max_ms_, lag_ms);
}

double realtime_lag::quantile_ms(double q) const {
    if (steps_ == 0) return 0;
    const auto wanted = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(steps_)));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b + 1 < bins; ++b)
        if ((seen += count_[b]) >= wanted) return std::min(max_ms_, static_cast<double>(b + 1) * bin_ms);
    return max_ms_;
}

std::uint64_t realtime_lag::over(double ms) const {
    std::uint64_t n = 0;
    for (auto b = std::min(bins - 1, static_cast<std::size_t>(std::llround(ms / bin_ms))); b < bins; ++b) n += count_[b];
    return n;
}

}  // namespace neuroloop::loop
