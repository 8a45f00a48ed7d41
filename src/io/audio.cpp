#include "neuroloop/io/audio.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

extern "C" {
#include <libavformat/avformat.h>
}

namespace neuroloop::io {

pcm read_wav(const std::string& path) {
    AVFormatContext* in = nullptr;
    if (avformat_open_input(&in, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error(fmt::format("{}: cannot be read as sound", path));
    struct closer {
        AVFormatContext*& c;
        ~closer() { avformat_close_input(&c); }
    } close_in{in};
    const AVCodecParameters* a = in->nb_streams == 1 ? in->streams[0]->codecpar : nullptr;
    if (!a || a->codec_type != AVMEDIA_TYPE_AUDIO || a->codec_id != AV_CODEC_ID_PCM_S16LE || a->ch_layout.nb_channels != 1)
        throw std::runtime_error(fmt::format("{}: {}", path, a ? fmt::format("{} with {} channels", avcodec_get_name(a->codec_id), a->ch_layout.nb_channels)
                                                                : "not one audio stream"));
    pcm clip;
    clip.rate_hz = a->sample_rate;
    // PCM packets are the samples themselves: no decoder needed
    AVPacket* packet = av_packet_alloc();
    while (packet && av_read_frame(in, packet) >= 0) {
        const std::size_t at = clip.samples.size();
        clip.samples.resize(at + static_cast<std::size_t>(packet->size) / 2);
        std::memcpy(clip.samples.data() + at, packet->data, (clip.samples.size() - at) * 2);
        av_packet_unref(packet);
    }
    av_packet_free(&packet);
    return clip;
}

pcm mix(std::span<const audio_cue> cues, int rate_hz, double length_s) {
    const auto n = static_cast<std::ptrdiff_t>(std::lround(std::max(0.0, length_s) * rate_hz));
    std::vector<float> sum(static_cast<std::size_t>(n), 0.f);
    for (const auto& c : cues) {
        const auto start = static_cast<std::ptrdiff_t>(std::lround(c.t_s * rate_hz));
        const auto& s = c.clip->samples;
        const std::ptrdiff_t from = std::max<std::ptrdiff_t>(0, -start), to = std::min<std::ptrdiff_t>(std::ssize(s), n - start);
        for (std::ptrdiff_t i = from; i < to; ++i) sum[static_cast<std::size_t>(start + i)] += static_cast<float>(c.gain) * s[static_cast<std::size_t>(i)];
    }
    pcm track{rate_hz, std::vector<std::int16_t>(sum.size())};
    std::transform(sum.begin(), sum.end(), track.samples.begin(), [](float v) { return static_cast<std::int16_t>(std::lround(std::clamp(v, -32768.f, 32767.f))); });
    return track;
}

}  // namespace neuroloop::io
