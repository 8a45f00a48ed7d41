#pragma once
// The sensor kinds, each defined in its own file.
#include <string>

#include "neuroloop/loop/sensor.hpp"

namespace neuroloop::loop {

/// Claims sense.<sensor>.<what> for the sensor. Its outputs are named by the sensor's entry in
/// the scene, so they are claimed there, together: a sensor none of whose outputs is read is
/// reported (one of several left unread is not).
inline std::size_t sensor_output(const sensor_args& a, const std::string& what) {
    return a.bus.declare_output("sense." + a.spec.name + "." + what, a.who, 0, a.spec.loc);
}

std::unique_ptr<sensor> make_gabor(const sensor_args& a);
std::unique_ptr<sensor> make_dvs(const sensor_args& a);
std::unique_ptr<sensor> make_colour_blob(const sensor_args& a);

}  // namespace neuroloop::loop
