#pragma once
// Settings shared by the object kinds: vectors and colours, given as lists of three numbers (the
// scenario reads a YAML list [x, y, z] as the text "x y z", which is also accepted).
#include <array>
#include <sstream>

#include <Eigen/Core>
#include <fmt/format.h>

#include "neuroloop/core/settings.hpp"

namespace neuroloop::world {

inline Eigen::Vector3d vector3_setting(core::settings_reader& r, const std::string& key, const std::string& fallback) {
    const std::string text = r.text(key, fallback);
    std::istringstream in(text);
    Eigen::Vector3d v;
    if (!(in >> v.x() >> v.y() >> v.z()) || !(in >> std::ws).eof())
        throw core::input_error(r.loc(key), fmt::format("{}: got '{}'", key, text), "a list of three numbers, e.g. [0, 0, 0.5]");
    return v;
}

/// "r g b" with components in [0, 1].
inline std::array<float, 4> colour_setting(core::settings_reader& r, const std::string& key, const std::string& fallback) {
    const Eigen::Vector3d c = vector3_setting(r, key, fallback);
    if (c.minCoeff() < 0 || c.maxCoeff() > 1)
        throw core::input_error(r.loc(key), fmt::format("{}: components must lie in [0, 1]", key), "[r, g, b], e.g. [0.1, 0.8, 0.2]");
    return {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()), 1.0f};
}

}  // namespace neuroloop::world
