#pragma once
// A benchmark figure over its repeats: the median, and the spread that says how far one run
// strays; a change counts as a regression only beyond both the tolerance and that spread, so a
// noisy machine does not cry wolf.
#include <algorithm>
#include <vector>

#include "median.hpp"

namespace neuroloop::app {

struct measured {
    double median = 0;
    double spread = 0;  ///< (max − min) / median over the repeats; 0 for a single run
};

inline measured measure(const std::vector<double>& v) {
    if (v.empty()) return {};
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    const double m = median(v);
    return {m, m != 0 && v.size() > 1 ? (*hi - *lo) / m : 0};
}

/// `worse_by`: the relative change in the direction that is worse (cost up, speed down).
inline bool regressed(double worse_by, double tolerance, double spread) { return worse_by > tolerance && worse_by > spread; }

}  // namespace neuroloop::app
