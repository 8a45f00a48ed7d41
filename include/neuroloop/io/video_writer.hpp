#pragma once
// The trial video, encoded on its own thread so the loop does not wait on the encoder: frames go
// through a bounded queue of preallocated images, each slot with its own pixels. H.264 in
// fragmented MP4 through FFmpeg's libraries, a keyframe and a fragment about every second, so
// that the part file of a run that was killed plays up to its last fragment; Motion-JPEG in AVI
// where no H.264 encoder is available. Like every output, the file appears under its name only
// once closed. frames() counts what the muxer accepted, not what was pushed.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "neuroloop/io/audio.hpp"

namespace neuroloop::io {

struct video_options {
    std::size_t queue_frames = 16;
    double encode_delay_ms = 0;  ///< extra time the encoder spends on each frame: tests slow it down with this
    /// false: push() encodes on the caller's thread, so that a run on one thread uses one core
    bool encoder_thread = true;
};

class video_writer {
public:
    /// The largest frame the encoders take: H.264's highest level holds 139264 macroblocks of
    /// 16 x 16 pixels (8192 x 4352), and no side may be longer than 8192 pixels.
    static constexpr int max_side_px = 8192;
    static constexpr long max_area_px = 139264L * 256;
    /// Why a width x height video cannot be encoded, or nothing if it can.
    static std::optional<std::string> size_problem(int width, int height);

    /// `path_stem` without extension ("<dir>/video"); throws std::runtime_error if no codec opens.
    video_writer(const std::string& path_stem, int width, int height, double fps, video_options options = {});
    ~video_writer();
    video_writer(const video_writer&) = delete;
    video_writer& operator=(const video_writer&) = delete;

    /// Queues a copy of `frame` (resized to the video's size). Waits up to `budget_ms` for a free
    /// slot (negative: as long as it takes); returns false, and counts the frame as dropped, if
    /// none freed up in time. Allocates nothing. Without an encoder thread it encodes the frame
    /// before it returns.
    bool push(const cv::Mat& frame, double budget_ms);
    /// Encodes what is queued, finishes the file and gives it its name; after a failure (see
    /// error()) the file keeps its part name. With `sound` (time 0 at the first frame), the
    /// file also gets it as an AAC track as long as the video (H.264 only: an AVI has none).
    void close(const pcm* sound = nullptr);

    const std::string& path() const;   ///< the final file name, video.mp4 or video.avi (video.part.* after a failure)
    const std::string& codec() const;  ///< "H.264" or "MJPG"
    std::size_t frames() const;        ///< written into the file so far
    std::size_t dropped() const;       ///< pushed but not queued for lack of a free slot
    std::size_t lost() const;          ///< queued but refused by the encoder or the file
    const std::string& error() const;  ///< the first encoding or writing failure, empty if none (valid after close)
    double encode_seconds() const;     ///< wall time spent encoding and writing
    double sound_seconds() const;      ///< wall time close() spent adding the sound track (valid after close)

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace neuroloop::io
