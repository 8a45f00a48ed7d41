#pragma once
// The sensing side of `neuroloop bench`: camera rendering at the robots' resolutions, the Gabor
// bank and the DVS emulator, each beside a bare reference measured in the same run.
#include <string>
#include <vector>

namespace neuroloop::loop {

struct sensing_figure {
    std::string name, unit;
    double value = 0;      ///< NeuroLoop's path
    double reference = 0;  ///< the bare reference; 0 where there is none
    std::string reference_name;
};

/// Runs each measurement for about `seconds` (median of `repeats`).
std::vector<sensing_figure> measure_sensing(double seconds, int repeats);

}  // namespace neuroloop::loop
