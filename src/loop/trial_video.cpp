#include "trial_video.hpp"

#include <chrono>

#include <fmt/format.h>

namespace neuroloop::loop {

namespace {
int frame_height(const render::camera_spec& observer, const brain::brain_model& brain) {
    return observer.height + (brain.n_neurons ? io::strip_height_px : 0);
}

std::vector<io::raster_group> groups_of(const brain::brain_model& m) {
    std::vector<io::raster_group> g;
    for (const auto& p : m.populations) g.push_back({p.name, p.first, p.size});
    return g;
}
}  // namespace

void trial_video::check_size(const render::camera_spec& observer, const brain::brain_model& brain) {
    if (const auto problem = io::video_writer::size_problem(observer.width, frame_height(observer, brain)))
        throw core::input_error(observer.loc, fmt::format("camera '{}' films the video: {}", observer.name, *problem),
                                fmt::format("width x height (plus {} px of raster strip with a brain) at most {} pixels, no side above {}", io::strip_height_px,
                                            io::video_writer::max_area_px, io::video_writer::max_side_px));
}

trial_video::trial_video(const std::string& dir, const camera_rig& rig, std::size_t observer, std::optional<std::size_t> inset,
                         const brain::brain_model& brain, std::shared_ptr<const sound_library> sounds, bool realtime, bool encoder_thread)
    : brain_(brain),
      observer_(observer),
      inset_(inset),
      realtime_(realtime),
      rate_hz_(rig.spec(observer).rate_hz),
      writer_(dir + "/video", rig.spec(observer).width, frame_height(rig.spec(observer), brain), rig.spec(observer).rate_hz,
              {.encoder_thread = encoder_thread}),
      strip_(groups_of(brain), 2000, {rig.spec(observer).width, io::strip_height_px}) {
    if (sounds) sound_.emplace(std::move(sounds));
}

std::optional<std::string> trial_video::note(double t_ms, std::string_view source, std::string_view event, std::string_view detail) {
    if (source.starts_with("actor.")) labels_.action = event;
    if (event == "sequence") labels_.behaviour = detail;
    return sound_ ? sound_->note(t_ms, source, event, detail) : std::nullopt;
}

void trial_video::close() {
    if (!sound_ || !first_frame_) return writer_.close();
    // one frame's time past the last frame: the writer cuts the track to the video's length
    const double frame_s = 1 / rate_hz_;
    const auto t0 = std::chrono::steady_clock::now();
    const auto track = sound_->mix(core::to_s(*first_frame_), core::to_s(last_frame_ - *first_frame_) + frame_s);
    const double mixing_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    writer_.close(&track);
    sound_s_ = mixing_s + writer_.sound_seconds();
}

void trial_video::frame(core::tick t, const camera_rig& rig, const std::vector<sense::dvs_event>* events) {
    labels_.t_s = core::to_s(t);
    if (!first_frame_) first_frame_ = t;
    last_frame_ = t;
    io::frame_inset inset;
    if (inset_ && events) {
        // what the DVS sensor reports, not what its camera renders: the frame period's events
        const auto& image = rig.image(*inset_);
        events_.create(image.size(), CV_8UC3);
        events_.setTo(event_background);
        for (const auto& e : *events) events_.at<cv::Vec3b>(e.y, e.x) = e.p > 0 ? event_on : event_off;
        inset.image = &events_, inset.label = "robot eye: DVS events";
    } else if (inset_) {
        inset.image = &rig.image(*inset_);
    }
    if (inset.image) {
        const auto size = rig.image(observer_).size();
        inset.corner = corner_ = io::inset_corner(size, inset.image->size(), rig.robot_box(observer_), corner_);
        inset_rect_ = io::inset_rect(size, inset.image->size(), corner_);
    }
    io::compose_frame(rig.image(observer_), inset, labels_, brain_.n_neurons ? &strip_ : nullptr, frame_);
    writer_.push(frame_, realtime_ ? realtime_budget_ms : -1);
}

}  // namespace neuroloop::loop
