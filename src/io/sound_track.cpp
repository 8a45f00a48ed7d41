#include "sound_track.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "av_output.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace neuroloop::io {

namespace {
struct muxing {
    AVFormatContext* in = nullptr;
    AVFormatContext* out = nullptr;
    AVCodecContext* enc = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;  ///< the video's, read from the input
    AVPacket* sound = nullptr;   ///< the encoder's
    AVStream *video = nullptr, *audio = nullptr;
    av_output file;
    std::string error;

    ~muxing() {
        av_frame_free(&frame);
        av_packet_free(&packet);
        av_packet_free(&sound);
        avcodec_free_context(&enc);
        avformat_free_context(out);
        avformat_close_input(&in);
    }

    bool fail(const char* doing, int err) {
        if (error.empty()) {
            char text[AV_ERROR_MAX_STRING_SIZE] = {};
            av_strerror(err, text, sizeof text);
            error = fmt::format("{}: {}", doing, text);
        }
        return false;
    }

    bool write(AVPacket* p) {
        if (const int r = av_interleaved_write_frame(out, p); r < 0) return fail("writing the sound track", r);
        return file.error() >= 0 || fail("writing the sound track", file.error());
    }

    /// Sends `f` (nullptr: the end) to the encoder and writes what comes out.
    bool encode(AVFrame* f) {
        if (const int r = avcodec_send_frame(enc, f); r < 0) return fail("encoding the sound", r);
        for (;;) {
            const int r = avcodec_receive_packet(enc, sound);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return true;
            if (r < 0) return fail("encoding the sound", r);
            av_packet_rescale_ts(sound, enc->time_base, audio->time_base);
            sound->stream_index = audio->index;
            if (!write(sound)) return false;
        }
    }

    bool open(const std::string& video_path, const std::string& out_path, int rate_hz) {
        int r = avformat_open_input(&in, video_path.c_str(), nullptr, nullptr);
        if (r < 0) return fail("reading the video", r);
        if (in->nb_streams != 1 || in->streams[0]->codecpar->codec_type != AVMEDIA_TYPE_VIDEO) return fail("reading the video", AVERROR_INVALIDDATA);
        const AVCodec* aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
        if (!aac) return (error = "no AAC encoder in this FFmpeg", false);
        if ((r = avformat_alloc_output_context2(&out, nullptr, "mp4", out_path.c_str())) < 0) return fail("choosing the container", r);
        video = avformat_new_stream(out, nullptr);
        audio = avformat_new_stream(out, nullptr);
        enc = avcodec_alloc_context3(aac);
        frame = av_frame_alloc();
        packet = av_packet_alloc();
        sound = av_packet_alloc();
        if (!video || !audio || !enc || !frame || !packet || !sound) return fail("setting up the sound", AVERROR(ENOMEM));
        if ((r = avcodec_parameters_copy(video->codecpar, in->streams[0]->codecpar)) < 0) return fail("copying the video", r);
        video->codecpar->codec_tag = 0;
        video->time_base = in->streams[0]->time_base;
        enc->sample_fmt = AV_SAMPLE_FMT_FLTP;  // the native encoder's only format
        enc->sample_rate = rate_hz;
        av_channel_layout_default(&enc->ch_layout, 1);
        enc->bit_rate = 48000;  // mono speech and noise: 48 kb/s is transparent enough at 22 kHz
        enc->time_base = {1, rate_hz};
        if (out->oformat->flags & AVFMT_GLOBALHEADER) enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        if ((r = avcodec_open2(enc, aac, nullptr)) < 0) return fail("opening the AAC encoder", r);
        if ((r = avcodec_parameters_from_context(audio->codecpar, enc)) < 0) return fail("setting up the sound", r);
        audio->time_base = enc->time_base;
        frame->format = enc->sample_fmt, frame->sample_rate = rate_hz, frame->nb_samples = enc->frame_size;
        if ((r = av_channel_layout_copy(&frame->ch_layout, &enc->ch_layout)) < 0 || (r = av_frame_get_buffer(frame, 0)) < 0) return fail("allocating sound frames", r);
        if ((r = file.open(out, out_path)) < 0) return fail("creating the file", r);
        out->max_interleave_delta = 0;  // wait for both streams: packets interleaved by time
        if ((r = avformat_write_header(out, nullptr)) < 0) return fail("writing the header", r);
        return true;
    }
};
}  // namespace

std::string add_sound_track(const std::string& video_path, const std::string& out_path, const pcm& track, double length_s) {
    muxing m;
    if (!m.open(video_path, out_path, track.rate_hz)) return m.error;
    const auto total = static_cast<std::int64_t>(std::lround(length_s * track.rate_hz));
    std::int64_t next = 0;  // the first sample not yet sent to the encoder
    // the sound up to `until` (a sample index), a frame of the encoder's size at a time
    const auto sound_until = [&](std::int64_t until) {
        for (; next < std::min(until, total); next += m.enc->frame_size) {
            if (const int r = av_frame_make_writable(m.frame); r < 0) return m.fail("encoding the sound", r);
            const int n = static_cast<int>(std::min<std::int64_t>(m.enc->frame_size, total - next));
            auto* out = reinterpret_cast<float*>(m.frame->data[0]);
            for (int i = 0; i < n; ++i) {
                const auto k = static_cast<std::size_t>(next + i);
                out[i] = k < track.samples.size() ? track.samples[k] / 32768.f : 0.f;
            }
            m.frame->nb_samples = n;
            m.frame->pts = next;
            if (!m.encode(m.frame)) return false;
        }
        return true;
    };
    const AVRational in_base = m.in->streams[0]->time_base;
    int r = 0;
    while ((r = av_read_frame(m.in, m.packet)) >= 0) {
        if (!sound_until(av_rescale_q(m.packet->pts + m.packet->duration, in_base, {1, track.rate_hz}))) return m.error;
        av_packet_rescale_ts(m.packet, in_base, m.video->time_base);
        m.packet->stream_index = m.video->index;
        m.packet->pos = -1;
        if (!m.write(m.packet)) return m.error;
    }
    if (r != AVERROR_EOF) return m.fail("reading the video", r), m.error;
    if (!sound_until(total) || !m.encode(nullptr)) return m.error;
    if ((r = av_write_trailer(m.out)) < 0) return m.fail("finishing the video", r), m.error;
    if (!m.file.close()) return m.fail("closing the video", AVERROR(EIO)), m.error;
    return {};
}

}  // namespace neuroloop::io
