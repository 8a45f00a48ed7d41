#pragma once
// The byte stream a muxer writes through: our own descriptor, so that a video file is created
// as every output is, never through a link or over a file this run did not make. Shared by the
// video encoder and the pass that adds the sound track.
#include <string>

extern "C" {
#include <libavformat/avformat.h>
}

namespace neuroloop::io {

class av_output {
public:
    av_output() = default;
    ~av_output() { close(); }
    // the byte stream holds the descriptor's address
    av_output(const av_output&) = delete;
    av_output& operator=(const av_output&) = delete;

    /// Creates `path` and makes it `out`'s byte stream; throws write_error if the name exists
    /// already (a file or link this run did not write); otherwise returns 0 or an AVERROR.
    int open(AVFormatContext* out, const std::string& path);
    /// The stream's sticky error: the muxer may report a full disk only there. 0 if none.
    int error() const { return bytes_ ? bytes_->error : 0; }
    /// Flushes and closes the file; false if the last bytes did not reach it.
    bool close();

private:
    int fd_ = -1;
    AVIOContext* bytes_ = nullptr;
};

}  // namespace neuroloop::io
