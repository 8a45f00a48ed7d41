#include "camera_rig.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "neuroloop/core/assert.hpp"
#include "robot_framing.hpp"

namespace neuroloop::loop {

namespace {
Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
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
        camera cam;
        cam.spec = c, cam.step = step, cam.image = cv::Mat(c.height, c.width, CV_8UC3, cv::Scalar(0, 0, 0));
        cam.view.width = c.width, cam.view.height = c.height, cam.view.hfov_rad = c.hfov_deg * M_PI / 180, cam.view.floor = c.floor;
        if (c.robot.empty()) cam.view.pose = looking(vec(c.xyz_m), vec(c.look_at_m));
        if (!c.follow.empty()) {
            if (!w.robot_model_of(c.follow)) throw core::input_error(c.loc, fmt::format("camera '{}': no robot '{}' to follow", c.name, c.follow), "the name of a robot in world.robots");
            cam.outline.emplace(w, c.follow);
        }
        cam.mount.linear() = (Eigen::AngleAxisd(c.rpy_rad[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(c.rpy_rad[1], Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(c.rpy_rad[0], Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
        if (c.pushed()) {
            auto inbox = std::make_unique<sense::frame_inbox>(cv::Size(c.width, c.height));
            cam.inbox = inbox.get();
            cam.min_gap = static_cast<core::tick>(std::llround(core::ticks_per_s / (2 * c.rate_hz)));
            cam.live = std::move(inbox);
        } else if (!c.source.empty()) {
            cam.live = std::make_unique<sense::video_input>(sense::video_spec{c.source, c.width, c.height, false, c.source_loc});
        }
        cams_.push_back(std::move(cam));
    }
    for (std::size_t l = 0; l < lane_count; ++l) {
        auto& lane = lanes_[l];
        lane.views.reserve(cams_.size()), lane.outs.reserve(cams_.size()), lane.members.reserve(cams_.size());
        lane.reading.rig = this, lane.reading.lane = l;
    }
}

camera_rig::~camera_rig() = default;

std::optional<std::size_t> camera_rig::find(const std::string& name) const {
    for (std::size_t i = 0; i < cams_.size(); ++i)
        if (cams_[i].spec.name == name) return i;
    return std::nullopt;
}

void camera_rig::deliver_to_sensors(std::size_t i) {
    NEUROLOOP_ASSERT(idle());
    cams_[i].lane = 0;
}

void camera_rig::read_by(std::size_t i, sensor& s) {
    deliver_to_sensors(i);
    cams_[i].readers.push_back(&s);
}

void camera_rig::read_frames(std::size_t l) {
    auto& lane = lanes_[l];
    for (const auto i : lane.members) read_frame(cams_[i], lane.taken_t, lane.reading_s);
}

void camera_rig::read_frame(const camera& c, core::tick t, double& seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    for (auto* s : c.readers) s->read(t, c.image);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void camera_rig::track(std::size_t i, const std::string& robot, const world::world& w) {
    NEUROLOOP_ASSERT(idle());
    if (!cams_[i].outline) cams_[i].outline.emplace(w, robot);
}

void camera_rig::frame_robot(camera& c, core::tick t, const world::world& w) {
    c.outline->corners(w, c.corners);
    if (!c.spec.follow.empty()) {
        Eigen::AlignedBox3d bounds;
        for (const auto& p : c.corners) bounds.extend(p);
        const Eigen::Vector3d centre = bounds.center();
        if (!c.followed_t) c.followed = centre;
        else c.followed += (1 - std::exp(-core::to_s(t - *c.followed_t) / c.spec.follow_lag_s)) * (centre - c.followed);
        c.followed_t = t;
        c.view.pose = looking(c.followed + vec(c.spec.xyz_m) - vec(c.spec.look_at_m), c.followed);
    }
    c.taken_box.reset();
    if (const auto b = projected_box(c.view, c.corners)) {
        const cv::Rect2d in_image = *b & cv::Rect2d(0, 0, c.view.width, c.view.height);
        if (in_image.area() > 0) c.taken_box = in_image;
    }
}

void camera_rig::ignore(std::size_t i) {
    NEUROLOOP_ASSERT(idle());
    cams_[i].lane = lane_count;
}

void camera_rig::clock_only(std::size_t i) {
    NEUROLOOP_ASSERT(idle());
    cams_[i].clock = true;
}

bool camera_rig::take(core::tick t, const world::world& w) {
    bool any = false, due[lane_count] = {false, false};
    core::tick latency = max_latency;
    for (auto& c : cams_) {
        // frame k at the first step at or after k / rate: a 60 Hz camera in 1 ms steps takes 16 or 17 ms
        const auto frame_at = [&](core::tick u) { return std::floor(core::to_s(u) * c.spec.rate_hz + 1e-9); };
        // a browser's frame is taken at the first step after it arrives, as a device's would be:
        // waiting for the camera's clock would add up to a period to what the person sees the
        // robot answer; a page sending faster than twice the rate only has its frames replaced
        const bool arrived = c.inbox ? c.inbox->waiting() && (!c.taken_any || t - c.taken_t >= c.min_gap) : t == 0 || frame_at(t) != frame_at(t - c.step);
        c.fresh = c.lane < lane_count && arrived;
        // a paced run never waits for a filmed frame: one whose last frame is still drawing skips this one
        if (c.fresh && c.lane == 1 && !c.live && (filming_held_ || (film_unwaited_ && lanes_[1].state == batch::posted && lanes_[1].renderer->busy())))
            c.fresh = false, ++filmed_skipped_;
        any |= c.fresh;
        if (!c.fresh) continue;
        if (c.live) {
            // a file plays at its own rate, whatever the camera's: the frame due at t, and at
            // the end of a file the last frame stays
            // a browser's frames come when the network brings them: a camera due before the next
            // one has nothing new to deliver, and its sensors wait for it as for a slow device's
            if (!c.live->read_at(core::to_s(t), c.image) && c.inbox) continue;
            c.ready = true, c.taken_t = t, c.taken_any = true;
            read_frame(c, t, live_reading_s_);
            continue;
        }
        due[c.lane] = true;
        if (c.lane == 0) latency = std::min(latency, std::max(c.step, std::min(max_latency, static_cast<core::tick>(std::llround(core::ticks_per_s / c.spec.rate_hz)))));
    }
    for (std::size_t l = 0; l < lane_count; ++l) {
        if (!due[l]) continue;
        auto& lane = lanes_[l];
        // the lane's last frames are delivered now, as the new ones replace them: the filmed ones
        // to this step's video, the sensors' ones (taken by another camera's frame before their
        // latency was up) to the next step's sensors
        if (lane.state == batch::posted) lane.renderer->finish(), lane.state = batch::drawn;
        if (lane.state == batch::drawn) deliver(l, l == 0);
        NEUROLOOP_ASSERT(lane.state == batch::idle);
        lane.views.clear(), lane.outs.clear(), lane.members.clear();
        for (std::size_t i = 0; i < cams_.size(); ++i) {
            auto& c = cams_[i];
            if (c.lane != l || !c.fresh || c.live) continue;
            // a clock camera's frame is due like the others, so its sensors see it after the same
            // latency, but there is nothing to draw
            lane.members.push_back(i);
            if (c.clock) continue;
            if (!c.spec.robot.empty()) c.view.pose = w.link_pose(c.spec.robot, c.spec.link) * c.mount;
            if (c.outline) frame_robot(c, t, w);
            lane.views.push_back(c.view);
            lane.outs.push_back(&c.image);
        }
        if (!lane.views.empty()) w.visuals(lane.visuals);
        lane.taken_t = t;
        lane.due_t = t + latency;
        lane.state = batch::taken;
    }
    return any;
}

void camera_rig::begin_render() {
    for (auto& c : cams_) {
        c.delivered = c.ready;
        if (c.ready) c.delivered_t = c.taken_t, c.ready = false;
    }
    for (std::size_t l = 0; l < lane_count; ++l) {
        auto& lane = lanes_[l];
        if (lane.state != batch::taken) continue;
        if (lane.views.empty()) {  // clock cameras only: nothing to draw, nothing to wait for
            read_frames(l);
            lane.state = batch::drawn;
            continue;
        }
        renderer_of(l).begin(lane.visuals, lane.views, lane.outs, &lane.reading);
        lane.state = batch::posted;
    }
}

void camera_rig::wait_for_drawing() {
    for (auto& lane : lanes_)
        if (lane.state == batch::posted) lane.renderer->finish(), lane.state = batch::drawn;
}

void camera_rig::finish_render(core::tick t) {
    auto& lane = lanes_[0];
    if (t < lane.due_t) return;
    if (lane.state == batch::posted) lane.renderer->finish(), lane.state = batch::drawn;
    if (lane.state == batch::drawn) deliver(0);
}

void camera_rig::finish_all() {
    wait_for_drawing();
    for (std::size_t l = 0; l < lane_count; ++l)
        if (lanes_[l].state == batch::drawn) deliver(l);
}

render::renderer& camera_rig::renderer_of(std::size_t l) {
    // each lane draws on a renderer of its own, so the filmed frames never hold up the sensors'
    auto& r = lanes_[l].renderer;
    if (!r) r = std::make_unique<render::renderer>(l, lane_count, l == 1 ? render::frames_for::film : render::frames_for::sensors);
    return *r;
}

void camera_rig::deliver(std::size_t l, bool next_step) {
    auto& lane = lanes_[l];
    for (const auto i : lane.members) {
        auto& c = cams_[i];
        c.box = c.taken_box;
        if (next_step) c.ready = true, c.taken_t = lane.taken_t;
        else c.delivered = true, c.delivered_t = lane.taken_t;
    }
    rendered_ += lane.views.size();  // clock cameras draw nothing
    lane.state = batch::idle;
}

void camera_rig::capture(core::tick t, const world::world& w) {
    take(t, w);
    begin_render();
    finish_all();
}

void camera_rig::warm_up(const world::world& w) {
    NEUROLOOP_ASSERT(idle());
    std::vector<world::visual> visuals;
    w.visuals(visuals);
    std::vector<render::camera_view> views[lane_count];
    std::vector<cv::Mat> scratch(cams_.size());
    std::vector<cv::Mat*> outs[lane_count];
    for (std::size_t i = 0; i < cams_.size(); ++i) {
        const auto& c = cams_[i];
        if (c.live || c.clock || c.lane == lane_count) continue;
        views[c.lane].push_back(c.view), outs[c.lane].push_back(&scratch[i]);
    }
    // both lanes at once: each renderer starts its context and draws on a core of its own
    for (std::size_t l = 0; l < lane_count; ++l)
        if (!views[l].empty()) renderer_of(l).begin(visuals, views[l], outs[l]);
    for (std::size_t l = 0; l < lane_count; ++l) {
        if (views[l].empty()) continue;
        lanes_[l].renderer->finish();
        lanes_[l].warm_up_s = lanes_[l].renderer->drawing_seconds();
    }
}

}  // namespace neuroloop::loop
