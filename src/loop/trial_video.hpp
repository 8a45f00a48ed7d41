#pragma once
// video.mp4 of a trial: the observer camera's frames with the robot-eye inset, labels for the
// robot's behaviour and the actor's action, and the spike-raster strip, handed to the encoder
// thread. Without --realtime the loop waits for a free slot so every frame is kept; with it, a
// frame that finds the queue full for longer than the budget is dropped and counted.
#include <optional>
#include <string>
#include <string_view>

#include "camera_rig.hpp"
#include "neuroloop/brain/brain.hpp"
#include "neuroloop/io/video_frame.hpp"
#include "neuroloop/io/video_writer.hpp"

namespace neuroloop::loop {

class trial_video {
public:
    static constexpr double realtime_budget_ms = 5;

    /// Throws input_error at the observer camera's entry if its frames, with the raster strip
    /// when there is a brain, are larger than the encoder takes: refused before the run starts
    /// rather than filmed into a file that holds no frames.
    static void check_size(const render::camera_spec& observer, const brain::brain_model& brain);

    trial_video(const std::string& dir, const camera_rig& rig, std::size_t observer, std::optional<std::size_t> inset,
                const brain::brain_model& brain, bool realtime);
    io::raster_strip& strip() { return strip_; }
    /// Keeps the latest behaviour (a motor program's sequence) and actor action for the labels.
    void note(std::string_view source, std::string_view event, std::string_view detail);
    /// Composes and queues the observer's frame taken at t.
    void frame(core::tick t, const camera_rig& rig);
    void close() { writer_.close(); }
    const io::video_writer& writer() const { return writer_; }

private:
    const brain::brain_model& brain_;
    std::size_t observer_;
    std::optional<std::size_t> inset_;
    bool realtime_;
    io::video_writer writer_;
    io::raster_strip strip_;
    io::frame_labels labels_;
    cv::Mat frame_;
};

}  // namespace neuroloop::loop
