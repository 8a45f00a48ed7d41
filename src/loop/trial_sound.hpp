#pragma once
// The sound track of video.mp4: the clips of the scene's sound files (named by its motion
// programs' motor files), loaded once with the model, and the cues a filmed trial collects from
// its events — a program's `sound` row plays that program's clip of the name, an actor's `say`
// plays the clip of its text — mixed when the trial ends, time 0 at the video's first frame.
// A scene whose motor files name no sound file gets a video without a sound track.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "neuroloop/io/audio.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::loop {

struct sound_library {
    struct clip {
        std::string source;  ///< the program ("motor.<name>") whose `sound` rows play it; "" for speech
        std::string key;     ///< the sound's name, or the text said
        io::pcm pcm;
        double offset_s = 0, gain = 1;
    };
    int rate_hz = 0;
    std::vector<clip> clips;
    std::vector<std::string> files;  ///< the sound files, for the warnings

    /// The clip an event plays, if any.
    const clip* find(std::string_view source, std::string_view event, std::string_view detail) const;
};

/// Reads the WAV files of the scene's sound files; nullptr if no motor file names one. Throws
/// core::input_error at a clip whose file is not mono 16-bit PCM at its sound file's rate, or at
/// a second sound file's rate that differs from the first's.
std::shared_ptr<const sound_library> load_sounds(const scenario::scenario_spec& spec);

class trial_sound {
public:
    explicit trial_sound(std::shared_ptr<const sound_library> library) : library_(std::move(library)) {}
    /// Keeps the cue an event plays. A `sound` or `say` that plays nothing returns a warning for
    /// events.csv, the first time for each name or text.
    std::optional<std::string> note(double t_ms, std::string_view source, std::string_view event, std::string_view detail);
    /// The track over [t0_s, t0_s + length_s) of the trial's time.
    io::pcm mix(double t0_s, double length_s) const;

private:
    std::shared_ptr<const sound_library> library_;
    std::vector<io::audio_cue> cues_;
    std::vector<std::string> warned_;
};

}  // namespace neuroloop::loop
