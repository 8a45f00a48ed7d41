#include "camera_rig.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "neuroloop/core/assert.hpp"

namespace neuroloop::loop {

namespace {
world::transform looking(const std::array<double, 3>& from, const std::array<double, 3>& to) {
    const Eigen::Vector3d eye(from[0], from[1], from[2]), target(to[0], to[1], to[2]);
    const Eigen::Vector3d x = (target - eye).normalized();
    Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
    if (y.norm() < 1e-9) y = Eigen::Vector3d::UnitY();  // looking straight up or down
    y.normalize();
    world::transform t = world::transform::Identity();
    t.linear().col(0) = x, t.linear().col(1) = y, t.linear().col(2) = x.cross(y);
    t.translation() = eye;
    return t;
}
}  // namespace

camera_rig::camera_rig(std::vector<render::camera_spec> cameras, const world::world& w, core::tick step) {
    for (auto& c : cameras) {
        if (c.rate_hz * core::to_s(step) > 1 + 1e-9)
            throw core::input_error(c.rate_loc, fmt::format("camera '{}': rate {} Hz is above one frame per loop step of {} ms", c.name, c.rate_hz, core::to_ms(step)),
                                    fmt::format("a rate of at most {} Hz", 1 / core::to_s(step)));
        if (!c.robot.empty()) {
            const auto* m = w.robot_model_of(c.robot);
            if (!m) throw core::input_error(c.robot_loc, fmt::format("camera '{}': no robot '{}'", c.name, c.robot), "the name of a robot in world.robots");
            if (m->link_index(c.link) < 0)
                throw core::input_error(c.loc, fmt::format("camera '{}': robot '{}' has no link '{}'", c.name, c.robot, c.link), "a link of " + m->file);
        }
        camera cam{c, step, {}, cv::Mat(c.height, c.width, CV_8UC3, cv::Scalar(0, 0, 0)), false, nullptr, world::transform::Identity()};
        cam.view.width = c.width, cam.view.height = c.height, cam.view.hfov_rad = c.hfov_deg * M_PI / 180, cam.view.floor = c.floor;
        if (c.robot.empty()) cam.view.pose = looking(c.xyz_m, c.look_at_m);
        cam.mount.linear() = (Eigen::AngleAxisd(c.rpy_rad[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(c.rpy_rad[1], Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(c.rpy_rad[0], Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
        if (!c.source.empty()) cam.live = std::make_unique<sense::video_input>(sense::video_spec{c.source, c.width, c.height, false, c.source_loc});
        cams_.push_back(std::move(cam));
    }
    views_.reserve(cams_.size()), outs_.reserve(cams_.size());
    for (const auto& c : cams_)
        if (!c.live) renderer_ = std::make_unique<render::renderer>();
}

camera_rig::~camera_rig() = default;

std::optional<std::size_t> camera_rig::find(const std::string& name) const {
    for (std::size_t i = 0; i < cams_.size(); ++i)
        if (cams_[i].spec.name == name) return i;
    return std::nullopt;
}

bool camera_rig::take(core::tick t, const world::world& w) {
    NEUROLOOP_ASSERT(!rendering_);
    views_.clear(), outs_.clear();
    bool any = false;
    for (auto& c : cams_) {
        // frame k at the first step at or after k / rate: a 60 Hz camera in 1 ms steps takes 16 or 17 ms
        const auto frame_at = [&](core::tick u) { return std::floor(core::to_s(u) * c.spec.rate_hz + 1e-9); };
        c.fresh = t == 0 || frame_at(t) != frame_at(t - c.step);
        any |= c.fresh;
        if (!c.fresh) continue;
        if (c.live) {
            // a file plays at its own rate, whatever the camera's: the frame due at t, and at
            // the end of a file the last frame stays
            c.live->read_at(core::to_s(t), c.image);
            continue;
        }
        if (views_.empty()) w.visuals(visuals_);
        if (!c.spec.robot.empty()) c.view.pose = w.link_pose(c.spec.robot, c.spec.link) * c.mount;
        views_.push_back(c.view);
        outs_.push_back(&c.image);
    }
    return any;
}

void camera_rig::begin_render() {
    NEUROLOOP_ASSERT(!rendering_);
    if (views_.empty()) return;
    render_start_ = std::chrono::steady_clock::now();
    renderer_->begin(visuals_, views_, outs_);
    rendering_ = true;
}

void camera_rig::finish_render() {
    if (!rendering_) return;
    rendering_ = false;
    renderer_->finish();
    // wall time from the hand-over to the frames being ready: with physics overlapping, more
    // than the renderer's own work
    render_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - render_start_).count();
    rendered_ += views_.size();
    views_.clear(), outs_.clear();
}

void camera_rig::capture(core::tick t, const world::world& w) {
    take(t, w);
    begin_render();
    finish_render();
}

void camera_rig::warm_up(const world::world& w) {
    NEUROLOOP_ASSERT(!rendering_);
    w.visuals(visuals_);
    cv::Mat scratch;
    for (auto& c : cams_)
        if (!c.live) renderer_->render(visuals_, c.view, scratch);
}

render::camera_spec default_observer(const world::world& w) {
    render::camera_spec c;
    c.name = "observer";
    const auto robots = w.robot_names();
    Eigen::Vector3d at(0, 0, 0.2);
    if (!robots.empty()) {
        const auto* m = w.robot_model_of(robots.front());
        at = w.link_pose(robots.front(), m->links[m->root].name).translation();
    }
    // from the robot's right side and a little ahead, so whoever stands before it is in view too
    c.xyz_m = {at.x() + 0.5, at.y() - 3.4, at.z() + 0.9};
    c.look_at_m = {at.x() + 0.5, at.y(), at.z() + 0.55};
    c.width = 640, c.height = 480, c.hfov_deg = 60, c.rate_hz = 25;
    return c;
}

}  // namespace neuroloop::loop
