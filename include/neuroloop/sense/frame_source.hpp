#pragma once
// A camera's frames from outside the simulation, in place of rendering: a video file or a device
// (video_input.hpp), or frames a browser sends (frame_inbox.hpp).
#include <opencv2/core/mat.hpp>

namespace neuroloop::sense {

class frame_source {
public:
    virtual ~frame_source() = default;
    /// The frame a camera due at `t_s` sees, BGR at the camera's size, into `frame`; false,
    /// and `frame` untouched, when there is no newer one than the frame returned last.
    virtual bool read_at(double t_s, cv::Mat& frame) = 0;
};

}  // namespace neuroloop::sense
