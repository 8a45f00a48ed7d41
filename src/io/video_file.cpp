#include "video_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "av_output.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace neuroloop::io {

const video_codec video_file::codecs[2] = {{".mp4", "H.264"}, {".avi", "MJPG"}};

struct video_file::impl {
    AVFormatContext* out = nullptr;
    AVCodecContext* enc = nullptr;
    AVStream* stream = nullptr;
    AVFrame* picture = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* to_yuv = nullptr;
    av_output file;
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
            if (file.error() < 0) return fail("writing the video", file.error());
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
        if ((r = file.open(out, path)) < 0) return (void)fail("creating the file", r);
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
    if (!m.file.close()) ok = m.fail("closing the video", AVERROR(EIO));
    m.open = false;
    return ok;
}

std::size_t video_file::frames() const { return impl_->frames; }
const std::string& video_file::error() const { return impl_->error; }

}  // namespace neuroloop::io
