// Static scenery: geoms with no body, so they collide but never move.
//   ground  the plane z = 0
//   box     size_m = "x y z" centred at xyz_m = "x y z", yaw_deg about z (walls, screens, steps)
//   pole    a vertical cylinder of radius_m and height_m standing at x_m, y_m
#include <sstream>

#include <Eigen/Core>

#include <fmt/format.h>

#include "scene_object.hpp"

namespace neuroloop::world {

namespace {

class static_geom final : public scene_object {};

Eigen::Vector3d vector3(core::settings_reader& r, const std::string& key, const std::string& fallback) {
    const std::string text = r.text(key, fallback);
    std::istringstream in(text);
    Eigen::Vector3d v;
    if (!(in >> v.x() >> v.y() >> v.z()) || !(in >> std::ws).eof())
        throw core::input_error(r.loc(key), fmt::format("{}: got '{}'", key, text), "three numbers separated by spaces, e.g. \"0 0 0.5\"");
    return v;
}

}  // namespace

std::unique_ptr<scene_object> make_ground(const object_spec& s, object_context& c) {
    core::settings_reader r(s.settings, s.name);
    r.finish();
    c.ph.tag(dCreatePlane(c.ph.space(), 0, 0, 1, 0), {});
    return std::make_unique<static_geom>();
}

std::unique_ptr<scene_object> make_box(const object_spec& s, object_context& c) {
    core::settings_reader r(s.settings, s.name);
    const Eigen::Vector3d size = vector3(r, "size_m", "1 1 1"), at = vector3(r, "xyz_m", "0 0 0.5");
    const double yaw = r.number("yaw_deg", 0, -360, 360) * M_PI / 180;
    r.finish();
    if (size.minCoeff() <= 0) throw core::input_error(r.loc("size_m"), fmt::format("{}.size_m: sizes must be positive", s.name), "three positive lengths");
    const dGeomID g = dCreateBox(c.ph.space(), size.x(), size.y(), size.z());
    dGeomSetPosition(g, at.x(), at.y(), at.z());
    dMatrix3 rot;
    dRFromAxisAndAngle(rot, 0, 0, 1, yaw);
    dGeomSetRotation(g, rot);
    c.ph.tag(g, {});
    return std::make_unique<static_geom>();
}

std::unique_ptr<scene_object> make_pole(const object_spec& s, object_context& c) {
    core::settings_reader r(s.settings, s.name);
    const double x = r.number("x_m", 0, -1e4, 1e4), y = r.number("y_m", 0, -1e4, 1e4);
    const double radius = r.number("radius_m", 0.05, 1e-4, 100), height = r.number("height_m", 1, 1e-4, 1e3);
    r.finish();
    const dGeomID g = dCreateCylinder(c.ph.space(), radius, height);
    dGeomSetPosition(g, x, y, height / 2);
    c.ph.tag(g, {});
    return std::make_unique<static_geom>();
}

}  // namespace neuroloop::world
