#pragma once
// One encoded video file through FFmpeg's libraries, used by video_writer's encoder thread.
// OpenCV's VideoWriter cannot serve here: it passes no options to the muxer (so no fragmented
// MP4: a killed run left a 48-byte file without its index) and write() does not say whether a
// frame reached the file. Here every packet's fate is known, and frames() counts those written.
#include <cstddef>
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

namespace neuroloop::io {

/// An encoder the file can be written with: the container's extension and the codec's name.
struct video_codec {
    const char* ext;
    const char* name;
};

class video_file {
public:
    /// The codecs tried in turn: H.264 in fragmented MP4, then Motion-JPEG in AVI.
    static const video_codec codecs[2];

    /// Opens `path` for BGR frames of width x height (both even) at `fps`, with `codec`; check
    /// is_open(), and error() for why not.
    video_file(const std::string& path, const video_codec& codec, int width, int height, double fps);
    ~video_file();
    video_file(const video_file&) = delete;
    video_file& operator=(const video_file&) = delete;

    bool is_open() const;
    /// Encodes one BGR frame of the file's size; false (and error() says why) if the encoder or
    /// the file refused it. After a failure nothing more is written.
    bool write(const cv::Mat& bgr);
    /// Drains the encoder and writes the file's trailer; false on failure.
    bool finish();
    std::size_t frames() const;  ///< packets (one per frame) written into the file
    const std::string& error() const;

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace neuroloop::io
