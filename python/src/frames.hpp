#pragma once
// Camera frames and DVS events as NumPy arrays.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <pybind11/numpy.h>

#include "neuroloop/sense/dvs_emulator.hpp"

namespace neuroloop::python {

/// An 8-bit BGR frame as a new H×W×3 uint8 array in RGB order, as Python's image tools expect.
pybind11::array_t<std::uint8_t> rgb_array(const cv::Mat& bgr);

/// Events [from, end) as a new structured array with fields x, y, t_us, p (+1 on, −1 off).
pybind11::array events_array(const std::vector<sense::dvs_event>& events, std::size_t from);

}  // namespace neuroloop::python
