// The one list of sensor kinds known in scenario files.
#include <functional>

#include <fmt/format.h>

#include "neuroloop/core/registry.hpp"
#include "neuroloop/core/suggest.hpp"
#include "sensors.hpp"

namespace neuroloop::loop {

namespace {
using factory = std::function<std::unique_ptr<sensor>(const sensor_args&)>;
const core::registry<factory>& kinds() {
    static const core::registry<factory> list{{"gabor", make_gabor}, {"dvs", make_dvs}, {"colour_blob", make_colour_blob}};
    return list;
}
}  // namespace

std::vector<std::string> sensor_kinds() { return kinds().names(); }

std::unique_ptr<sensor> make_sensor(const sensor_args& a) {
    if (const auto* make = kinds().find(a.spec.kind))
        return (*make)({a.spec, a.camera, a.bus, a.seed, a.bus.declare_component(fmt::format("sensor '{}'", a.spec.name), a.spec.loc, a.camera.rate_hz)});
    throw core::input_error(a.spec.kind_loc, fmt::format("unknown sensor kind '{}'{}", a.spec.kind, core::did_you_mean(a.spec.kind, sensor_kinds())),
                            core::one_of(sensor_kinds()));
}

}  // namespace neuroloop::loop
