#pragma once
// The trial video, encoded on its own thread so the loop does not wait on the encoder: frames go
// through a bounded queue of preallocated images. H.264 in MP4 through OpenCV's FFmpeg backend,
// or Motion-JPEG in AVI where no H.264 encoder is available. Like every output, the file appears
// under its name only once closed (complete and playable, also after Ctrl-C).
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

namespace neuroloop::io {

class video_writer {
public:
    /// `path_stem` without extension ("<dir>/video"); throws std::runtime_error if no codec opens.
    video_writer(const std::string& path_stem, int width, int height, double fps, std::size_t queue_frames = 16);
    ~video_writer();
    video_writer(const video_writer&) = delete;
    video_writer& operator=(const video_writer&) = delete;

    /// Queues a copy of `frame` (resized to the video's size). Waits up to `budget_ms` for a free
    /// slot (negative: as long as it takes); returns false, and counts the frame as dropped, if
    /// none freed up in time.
    bool push(const cv::Mat& frame, double budget_ms);
    /// Encodes what is queued, finishes the file and gives it its name.
    void close();

    const std::string& path() const;   ///< the final file name, video.mp4 or video.avi
    const std::string& codec() const;  ///< "H.264" or "MJPG"
    std::size_t frames() const;        ///< encoded so far
    std::size_t dropped() const;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace neuroloop::io
