// Static scenery: geoms with no body, so they collide but never move.
//   ground  the plane z = 0
//   box     size_m = "x y z" centred at xyz_m, yaw_deg about z, colour (walls, screens, steps)
//   pole    a vertical cylinder of radius_m and height_m standing at x_m, y_m, colour; its axis
//           is published as world.<name>.pos.x/.y (a target to walk to or climb) and, with
//           touch: true, the force of whatever touches it as world.<name>.touch
//   image   a picture (file: PNG or JPEG) on a thin upright board of width_m × height_m centred
//           at xyz_m, facing along yaw_deg; drawn only, it does not collide (a backdrop)
#include <filesystem>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "object_settings.hpp"
#include "scene_object.hpp"
#include "neuroloop/core/input_file.hpp"

namespace neuroloop::world {

namespace {

dMatrix3* yaw_matrix(double yaw, dMatrix3& rot) {
    dRFromAxisAndAngle(rot, 0, 0, 1, yaw);
    return &rot;
}

transform pose_of(const Eigen::Vector3d& at, double yaw) {
    transform t = transform::Identity();
    t.translation() = at;
    t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
}

class drawn_shape final : public scene_object {
public:
    drawn_shape(shape s, transform pose, std::array<float, 4> rgba, std::string texture = {})
        : shape_(std::move(s)), pose_(pose), rgba_(rgba), texture_(std::move(texture)) {}
    void visuals(core::tick, std::vector<visual>& out) const override {
        out.push_back({&shape_, pose_, rgba_, false, texture_.empty() ? nullptr : &texture_});
    }

private:
    shape shape_;
    transform pose_;
    std::array<float, 4> rgba_;
    std::string texture_;
};

class no_visual final : public scene_object {};

// a drawn shape whose geom reports contact: publishes the force of the last physics substep
class touched_shape final : public scene_object {
public:
    touched_shape(std::unique_ptr<scene_object> drawn, const physics& ph, int slot, std::size_t out) : drawn_(std::move(drawn)), ph_(ph), slot_(slot), out_(out) {}
    void publish(core::tick, core::signal_bus& bus, std::vector<world_event>&) override { bus.write(out_, ph_.touch(slot_)); }
    void visuals(core::tick t, std::vector<visual>& out) const override { drawn_->visuals(t, out); }

private:
    std::unique_ptr<scene_object> drawn_;
    const physics& ph_;
    int slot_;
    std::size_t out_;
};

}  // namespace

std::unique_ptr<scene_object> make_ground(const object_spec& s, object_context& c) {
    core::settings_reader r(s.settings, s.name);
    r.finish();
    c.ph.tag(dCreatePlane(c.ph.space(), 0, 0, 1, 0), {});
    return std::make_unique<no_visual>();  // the renderer draws its own floor
}

std::unique_ptr<scene_object> make_box(const object_spec& s, object_context& c) {
    core::settings_reader r(s.settings, s.name);
    const Eigen::Vector3d size = vector3_setting(r, "size_m", "1 1 1"), at = vector3_setting(r, "xyz_m", "0 0 0.5");
    const double yaw = r.number("yaw_deg", 0, -360, 360) * M_PI / 180;
    const auto rgba = colour_setting(r, "colour", "0.7 0.7 0.7");
    r.finish();
    if (size.minCoeff() <= 0) throw core::input_error(r.loc("size_m"), fmt::format("{}.size_m: sizes must be positive", s.name), "three positive lengths");
    const dGeomID g = dCreateBox(c.ph.space(), size.x(), size.y(), size.z());
    dGeomSetPosition(g, at.x(), at.y(), at.z());
    dMatrix3 rot;
    dGeomSetRotation(g, *yaw_matrix(yaw, rot));
    c.ph.tag(g, {});
    shape box;
    box.size = size;
    return std::make_unique<drawn_shape>(box, pose_of(at, yaw), rgba);
}

std::unique_ptr<scene_object> make_pole(const object_spec& s, object_context& c) {
    core::settings_reader r(s.settings, s.name);
    const double x = r.number("x_m", 0, -1e4, 1e4), y = r.number("y_m", 0, -1e4, 1e4);
    const double radius = r.number("radius_m", 0.05, 1e-4, 100), height = r.number("height_m", 1, 1e-4, 1e3);
    const auto rgba = colour_setting(r, "colour", "0.6 0.45 0.3");
    const std::string touch = r.text("touch", "false");
    if (touch != "true" && touch != "false") throw core::input_error(r.loc("touch"), fmt::format("{}.touch: '{}'", s.name, touch), "true or false");
    r.finish();
    const dGeomID g = dCreateCylinder(c.ph.space(), radius, height);
    dGeomSetPosition(g, x, y, height / 2);
    c.bus.declare_output(fmt::format("world.{}.pos.x", s.name), c.who, x);
    c.bus.declare_output(fmt::format("world.{}.pos.y", s.name), c.who, y);
    geom_tag tag;
    if (touch == "true") tag.touch_slot = c.ph.add_touch_slot();
    c.ph.tag(g, tag);
    shape cyl;
    cyl.kind = shape_kind::cylinder;
    cyl.size = {radius, height, 0};
    auto drawn = std::make_unique<drawn_shape>(cyl, pose_of({x, y, height / 2}, 0), rgba);
    if (tag.touch_slot < 0) return drawn;
    return std::make_unique<touched_shape>(std::move(drawn), c.ph, tag.touch_slot, c.bus.declare_output(fmt::format("world.{}.touch", s.name), c.who));
}

std::unique_ptr<scene_object> make_image(const object_spec& s, object_context&) {
    core::settings_reader r(s.settings, s.name);
    const std::string file = r.text("file");
    const double w = r.number("width_m", 4, 1e-3, 1e4), h = r.number("height_m", 3, 1e-3, 1e4);
    const Eigen::Vector3d at = vector3_setting(r, "xyz_m", "3 0 1.5");
    const double yaw = r.number("yaw_deg", 180, -360, 360) * M_PI / 180;
    r.finish();
    core::require_regular_file(file, r.loc("file"), s.name + ".file: image");
    // its first bytes, so that a file that is no image fails here and not when first drawn
    if (!cv::haveImageReader(file))
        throw core::input_error(r.loc("file"), fmt::format("{}.file: '{}' is not an image OpenCV can read", s.name, core::echo(file)), "a PNG or JPEG file");
    shape board;
    board.size = {0.01, w, h};
    return std::make_unique<drawn_shape>(board, pose_of(at, yaw), std::array<float, 4>{1, 1, 1, 1}, file);
}

}  // namespace neuroloop::world
