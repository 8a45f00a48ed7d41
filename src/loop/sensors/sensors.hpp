#pragma once
// The sensor kinds, each defined in its own file.
#include "neuroloop/loop/sensor.hpp"

namespace neuroloop::loop {

std::unique_ptr<sensor> make_gabor(const sensor_args& a);
std::unique_ptr<sensor> make_dvs(const sensor_args& a);
std::unique_ptr<sensor> make_colour_blob(const sensor_args& a);

}  // namespace neuroloop::loop
