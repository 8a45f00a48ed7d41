#include <numbers>

#include "neuroloop/io/nwb_file.hpp"

namespace neuroloop::io {

namespace {
bool ends_with(std::string_view s, std::string_view end) { return s.size() >= end.size() && s.substr(s.size() - end.size()) == end; }
}  // namespace

// The channels' units as scenes/README.md gives them, then the project's naming rule that a
// number not in SI carries its unit as a suffix (tau_ms, yaw_deg). NWB keeps the stored numbers
// as they are and says how to reach the unit: value · conversion.
probe_unit unit_of_probe(std::string_view probe) {
    constexpr double deg = std::numbers::pi / 180;
    if (probe.starts_with("brain.")) {
        // neuron variables: only the membrane potential has one unit in every model (mV)
        if (ends_with(probe, "].v")) return {"volts", 1e-3};
        return {"n/a", 1};
    }
    struct rule {
        std::string_view suffix, unit;
        double conversion;
    };
    static constexpr rule rules[] = {
        {".angle", "radians", 1},        {".velocity", "radians/second", 1},
        {".imu.roll", "radians", 1},     {".imu.pitch", "radians", 1},
        {".imu.yaw", "radians", 1},      {".imu.wx", "radians/second", 1},
        {".imu.wy", "radians/second", 1}, {".imu.wz", "radians/second", 1},
        {".imu.ax", "meters/second^2", 1}, {".imu.ay", "meters/second^2", 1},
        {".imu.az", "meters/second^2", 1}, {".touch", "newtons", 1},
        {"_deg", "radians", deg},        {"_rad", "radians", 1},
        {"_rad_s", "radians/second", 1}, {"_hz", "hertz", 1},
        {"_ms", "seconds", 1e-3},        {"_s", "seconds", 1},
        {"_cm", "meters", 1e-2},         {"_mm", "meters", 1e-3},
        {"_m", "meters", 1},
    };
    for (const auto& r : rules)
        if (ends_with(probe, r.suffix)) return {std::string(r.unit), r.conversion};
    // positions and centres of mass: world.<thing>.pos.x, world.<robot>.com.y
    for (std::string_view p : {".pos.", ".com."}) {
        const auto at = probe.rfind(p);
        if (at != std::string_view::npos && probe.size() == at + p.size() + 1) return {"meters", 1};
    }
    return {"n/a", 1};
}

}  // namespace neuroloop::io
