#pragma once
// Sound for the trial video: mono 16-bit PCM clips read from WAV files, and mixed at given
// times into one track, which video_writer encodes beside the frames.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace neuroloop::io {

/// Mono 16-bit samples at rate_hz.
struct pcm {
    int rate_hz = 0;
    std::vector<std::int16_t> samples;
    double seconds() const { return rate_hz ? static_cast<double>(samples.size()) / rate_hz : 0; }
};

/// Reads a WAV file of mono 16-bit PCM (through FFmpeg's demuxer); throws std::runtime_error
/// naming the file and saying what it holds instead.
pcm read_wav(const std::string& path);

/// A clip to start at t_s (negative: its beginning is cut), scaled by gain.
struct audio_cue {
    double t_s = 0;
    const pcm* clip = nullptr;
    double gain = 1;
};

/// The sum of the cues' clips (each at rate_hz) over [0, length_s), clipped to 16 bits where
/// overlapping clips add up beyond it.
pcm mix(std::span<const audio_cue> cues, int rate_hz, double length_s);

}  // namespace neuroloop::io
