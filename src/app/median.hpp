#pragma once
// The benchmarks report medians of their repeats: robust to the odd run a busy machine slows.
#include <algorithm>
#include <vector>

namespace neuroloop::app {

/// The median (the mean of the middle two for an even count); 0 for none.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace neuroloop::app
