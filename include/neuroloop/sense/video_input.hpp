#pragma once
// Frames from outside the simulation — a video file or a camera — in place of a rendered camera,
// as seed 000's BRAINSTEM read captured images. Frames come out BGR at the requested size.
#include <memory>

#include <opencv2/core.hpp>

#include "neuroloop/sense/frame_source.hpp"
#include "neuroloop/sense/sense_spec.hpp"

namespace neuroloop::sense {

class video_input final : public frame_source {
public:
    /// Opens spec.source: all digits name a camera device ("0"), anything else a file. Throws
    /// core::input_error at spec.loc (or at the source itself when loc is empty), naming the
    /// source, if it cannot be opened.
    explicit video_input(const video_spec& spec);
    ~video_input() override;
    video_input(video_input&&) noexcept;
    video_input& operator=(video_input&&) noexcept;

    /// The next frame, resized to the requested size, into `frame` (reused when it has the right
    /// size and type). False at the end of a file that does not loop, or when a camera stops.
    bool read(cv::Mat& frame);
    /// The frame a viewer sees at time `t_s` of a file played from time 0: the latest stamped
    /// at or before t_s (frame k of a file at f frames a second is stamped k / f), so a file
    /// keeps its own timing whatever the rate it is read at. Frames passed over are skipped
    /// undecoded into pixels. False, and `frame` untouched, when that is still the frame
    /// returned last (or the file has ended). A camera device, or a file that declares no
    /// rate, gives its next frame as read() does.
    bool read_at(double t_s, cv::Mat& frame) override;

    /// Size of the frames read() returns.
    cv::Size frame_size() const;
    /// Frames per second the source declares (0 when it does not say).
    double fps() const;
    /// Frames in a file as its container declares them (0 for a camera or when unknown).
    int frame_count() const;
    /// Frames returned so far (not those skipped), across loops.
    long frames_read() const;
    bool is_camera() const;
    const video_spec& spec() const;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace neuroloop::sense
