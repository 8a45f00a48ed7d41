#pragma once
// video.mp4 of a trial: the observer camera's frames with the robot-eye inset (in the corner
// clear of the robot; a DVS eye as its events, ON and OFF in two colours), labels for the
// robot's behaviour and the actor's action, and the spike-raster strip, handed to the encoder
// thread (or, on one thread, encoded at once). Without --realtime the loop waits for a free slot
// so every frame is kept; with it, a frame that finds the queue full is dropped and counted: a
// paced loop never waits for the encoder. With the scene's sounds (trial_sound.hpp), close() gives the file a
// sound track whose time 0 is the first frame's: the file's frames are evenly spaced at the
// camera's rate, so the track keeps time with the trial unless frames were dropped.
#include <optional>
#include <string>
#include <string_view>

#include "camera_rig.hpp"
#include "trial_sound.hpp"
#include "neuroloop/brain/brain.hpp"
#include "neuroloop/io/video_frame.hpp"
#include "neuroloop/io/video_writer.hpp"
#include "neuroloop/sense/dvs_emulator.hpp"

namespace neuroloop::loop {

class trial_video {
public:
    static constexpr double realtime_budget_ms = 0;
    /// The DVS inset's colours (BGR): ON events green, OFF events red, on dark grey.
    static inline const cv::Vec3b event_on{60, 230, 60}, event_off{60, 60, 230}, event_background{40, 40, 40};

    /// Throws input_error at the observer camera's entry if its frames, with the raster strip
    /// when there is a brain, are larger than the encoder takes: refused before the run starts
    /// rather than filmed into a file that holds no frames.
    static void check_size(const render::camera_spec& observer, const brain::brain_model& brain);

    /// Without `encoder_thread` (a run on one thread) frames are encoded on the loop's thread.
    trial_video(const std::string& dir, const camera_rig& rig, std::size_t observer, std::optional<std::size_t> inset,
                const brain::brain_model& brain, std::shared_ptr<const sound_library> sounds, bool realtime, bool encoder_thread);
    io::raster_strip& strip() { return strip_; }
    /// Keeps the latest behaviour (a motor program's sequence) and actor action for the labels,
    /// and the sound an event plays; returns a warning for events.csv if it should play one but
    /// has none (trial_sound::note).
    std::optional<std::string> note(double t_ms, std::string_view source, std::string_view event, std::string_view detail);
    /// Composes and queues the observer's frame taken at t; with `events`, the inset draws
    /// them (the inset camera's DVS events since the last frame) instead of the camera's image.
    void frame(core::tick t, const camera_rig& rig, const std::vector<sense::dvs_event>* events);
    /// Finishes the file, with the sound track mixed from the events noted.
    void close();
    const io::video_writer& writer() const { return writer_; }
    /// Where the last frame's inset went in the observer's view (empty before a frame or without one).
    const cv::Rect& inset_rect() const { return inset_rect_; }
    /// The trial time of the first frame, which is the file's time 0 (0 before any frame).
    double start_s() const { return first_frame_ ? core::to_s(*first_frame_) : 0; }
    /// Whether close() gave the file a sound track.
    bool has_sound() const { return sound_ && first_frame_ && writer_.codec() == "H.264"; }
    /// Wall time close() spent mixing the sound track and adding it to the file.
    double sound_seconds() const { return sound_s_; }

private:
    const brain::brain_model& brain_;
    std::size_t observer_;
    std::optional<std::size_t> inset_;
    bool realtime_;
    double rate_hz_;  ///< the observer's frames per second
    io::video_writer writer_;
    io::raster_strip strip_;
    io::frame_labels labels_;
    std::optional<trial_sound> sound_;
    std::optional<core::tick> first_frame_;  ///< the trial time of the video's time 0
    core::tick last_frame_ = 0;
    double sound_s_ = 0;
    cv::Mat frame_, events_;
    int corner_ = 0;  ///< the inset's, kept while it stays clear of the robot
    cv::Rect inset_rect_;
};

}  // namespace neuroloop::loop
