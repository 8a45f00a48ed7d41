#pragma once
// A sensor as the scene declares it: spec only (sensor.hpp says what each kind does).
#include <string>

#include "neuroloop/core/error.hpp"
#include "neuroloop/core/settings.hpp"

namespace neuroloop::loop {

struct sensor_spec {
    std::string name, kind, camera;
    core::settings settings;
    core::source_loc loc, kind_loc, camera_loc;
};

}  // namespace neuroloop::loop
