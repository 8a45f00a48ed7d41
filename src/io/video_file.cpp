#include "video_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "neuroloop/io/output_file.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace neuroloop::io {

const video_codec video_file::codecs[2] = {{".mp4", "H.264"}, {".avi", "MJPG"}};

namespace {
// the muxer writes through our own descriptor, so that the part file is created as every
// output is: never through a link or over a file this run did not make
int write_bytes(void* fd, std::uint8_t* bytes, int n) {
    for (int done = 0; done < n;) {
        const ssize_t w = ::write(*static_cast<int*>(fd), bytes + done, static_cast<std::size_t>(n - done));
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) return AVERROR(errno);
        done += static_cast<int>(w);
    }
    return n;
}

std::int64_t seek_bytes(void* fd, std::int64_t offset, int whence) {
    if (whence == AVSEEK_SIZE) {
        struct stat st {};
        return ::fstat(*static_cast<int*>(fd), &st) == 0 ? st.st_size : AVERROR(errno);
    }
    const off_t at = ::lseek(*static_cast<int*>(fd), offset, whence & ~AVSEEK_FORCE);
    return at < 0 ? AVERROR(errno) : at;
}
}  // namespace

struct video_file::impl {
    AVFormatContext* out = nullptr;
    AVCodecContext* enc = nullptr;
    AVStream* stream = nullptr;
    AVFrame* picture = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* to_yuv = nullptr;
    AVIOContext* bytes = nullptr;
    int fd = -1;
    std::int64_t next_pts = 0;
    std::size_t frames = 0;
    bool started = false;  ///< the header is written: the file must be finished with a trailer
    bool open = false;     ///< frames may still be written
    std::string error;

    ~impl() {
        sws_freeContext(to_yuv);
        av_frame_free(&picture);
        av_packet_free(&packet);
        avcodec_free_context(&enc);
        avformat_free_context(out);
        close_file();
    }

    /// Flushes and closes the part file; false if the last bytes did not reach it.
    bool close_file() {
        if (!bytes) return true;
        avio_flush(bytes);
        bool ok = bytes->error >= 0;
        av_freep(&bytes->buffer);
        avio_context_free(&bytes);
        ok = ::close(fd) == 0 && ok;
        fd = -1;
        return ok;
    }

    bool fail(const char* doing, int err) {
        if (error.empty()) {
            char text[AV_ERROR_MAX_STRING_SIZE] = {};
            av_strerror(err, text, sizeof text);
            error = fmt::format("{}: {}", doing, text);
        }
        open = false;
        return false;
    }

    /// Hands the encoder's finished packets to the file.
    bool drain() {
        for (;;) {
            const int r = avcodec_receive_packet(enc, packet);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return true;
            if (r < 0) return fail("encoding", r);
            av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
            packet->stream_index = stream->index;
            if (const int w = av_interleaved_write_frame(out, packet); w < 0) return fail("writing the video", w);
            // the muxer may report a full disk only through the byte stream's sticky error
            if (bytes->error < 0) return fail("writing the video", bytes->error);
            ++frames;
        }
    }

    void open_file(const std::string& path, const video_codec& codec, int width, int height, double fps) {
        av_log_set_level(AV_LOG_ERROR);  // the encoder's statistics are no news; failures reach error
        const bool h264 = std::strcmp(codec.name, codecs[0].name) == 0;
        const AVCodec* c = h264 ? avcodec_find_encoder(AV_CODEC_ID_H264) : avcodec_find_encoder(AV_CODEC_ID_MJPEG);
        if (!c) {
            error = fmt::format("no {} encoder in this FFmpeg", codec.name);
            return;
        }
        if (const int r = avformat_alloc_output_context2(&out, nullptr, nullptr, path.c_str()); r < 0) return (void)fail("choosing the container", r);
        stream = avformat_new_stream(out, nullptr);
        enc = avcodec_alloc_context3(c);
        picture = av_frame_alloc();
        packet = av_packet_alloc();
        if (!stream || !enc || !picture || !packet) return (void)fail("setting up the encoder", AVERROR(ENOMEM));
        const AVRational rate = av_d2q(fps, 100000);
        enc->width = width, enc->height = height;
        enc->time_base = av_inv_q(rate), enc->framerate = rate;
        enc->pix_fmt = h264 ? AV_PIX_FMT_YUV420P : AV_PIX_FMT_YUVJ420P;
        // a keyframe about every second starts a fragment: a killed run's file plays to within
        // a second of where it stopped; no B-frames, so frames leave the encoder in order
        enc->gop_size = std::max(1, static_cast<int>(std::lround(fps)));
        enc->max_b_frames = 0;
        // one encoding thread, the writer's own: x264's frame threads would wake once a frame
        // each and take the cores from the physics and the renderer (measured on two cores: the
        // seed scenes ran 10-25 % faster filmed); one thread keeps up at 640x480, 25 fps
        enc->thread_count = 1;
        if (out->oformat->flags & AVFMT_GLOBALHEADER) enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        AVDictionary* codec_options = nullptr;
        if (h264) {
            av_dict_set(&codec_options, "preset", "veryfast", 0);
            av_dict_set(&codec_options, "crf", "20", 0);
        } else {
            enc->flags |= AV_CODEC_FLAG_QSCALE;  // constant quality, as good as the old writer's
            enc->global_quality = FF_QP2LAMBDA * 3;
        }
        int r = avcodec_open2(enc, c, &codec_options);
        av_dict_free(&codec_options);
        if (r < 0) return (void)fail("opening the encoder", r);
        if ((r = avcodec_parameters_from_context(stream->codecpar, enc)) < 0) return (void)fail("setting up the stream", r);
        stream->time_base = enc->time_base;
        // O_EXCL with O_CREAT never follows a link at the name
        fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0) {
            if (errno == EEXIST) throw write_error(fmt::format("cannot create {}: it exists already (a file or link this run did not write)", path));
            return (void)fail("creating the file", AVERROR(errno));
        }
        constexpr int buffer_bytes = 1 << 16;
        auto* buffer = static_cast<std::uint8_t*>(av_malloc(buffer_bytes));
        bytes = buffer ? avio_alloc_context(buffer, buffer_bytes, 1, &fd, nullptr, write_bytes, seek_bytes) : nullptr;
        if (!bytes) {
            av_free(buffer);
            return (void)fail("setting up the file", AVERROR(ENOMEM));
        }
        out->pb = bytes;
        AVDictionary* muxer_options = nullptr;
        if (h264) av_dict_set(&muxer_options, "movflags", "frag_keyframe+empty_moov+default_base_moof", 0);
        av_dict_set(&muxer_options, "flush_packets", "1", 0);  // each finished fragment goes to disk at once
        r = avformat_write_header(out, &muxer_options);
        av_dict_free(&muxer_options);
        if (r < 0) return (void)fail("writing the header", r);
        started = true;
        picture->format = enc->pix_fmt, picture->width = width, picture->height = height;
        if ((r = av_frame_get_buffer(picture, 0)) < 0) return (void)fail("allocating a picture", r);
        to_yuv = sws_getContext(width, height, AV_PIX_FMT_BGR24, width, height, enc->pix_fmt, SWS_BILINEAR, nullptr, nullptr, nullptr);
        if (!to_yuv) return (void)fail("setting up the colour conversion", AVERROR(EINVAL));
        if (!h264) picture->quality = enc->global_quality;
        open = true;
    }
};

video_file::video_file(const std::string& path, const video_codec& codec, int width, int height, double fps) : impl_(std::make_unique<impl>()) {
    impl_->open_file(path, codec, width, height, fps);
}

video_file::~video_file() = default;

bool video_file::is_open() const { return impl_->open; }

bool video_file::write(const cv::Mat& bgr) {
    auto& m = *impl_;
    if (!m.open) return false;
    if (const int r = av_frame_make_writable(m.picture); r < 0) return m.fail("encoding", r);
    const std::uint8_t* const rows[1] = {bgr.data};
    const int stride[1] = {static_cast<int>(bgr.step)};
    sws_scale(m.to_yuv, rows, stride, 0, bgr.rows, m.picture->data, m.picture->linesize);
    m.picture->pts = m.next_pts++;
    if (const int r = avcodec_send_frame(m.enc, m.picture); r < 0) return m.fail("encoding", r);
    return m.drain();
}

bool video_file::finish() {
    auto& m = *impl_;
    if (!m.started) return false;
    m.started = false;
    bool ok = m.open;
    if (ok) {
        const int r = avcodec_send_frame(m.enc, nullptr);
        ok = r >= 0 ? m.drain() : m.fail("encoding", r);
    }
    if (const int r = av_write_trailer(m.out); r < 0) ok = m.fail("finishing the video", r);
    if (!m.close_file()) ok = m.fail("closing the video", AVERROR(EIO));
    m.open = false;
    return ok;
}

std::size_t video_file::frames() const { return impl_->frames; }
const std::string& video_file::error() const { return impl_->error; }

}  // namespace neuroloop::io
