#pragma once
// What a robot's events sound like, as a sound file (models/aibo/sounds/sounds.yaml) says: the
// motor file names it, the loop mixes the clips into the video's sound track at the times of the
// events, and the live page may play the same files. Format: models/aibo/README.md, "Sounds".
#include <string>
#include <vector>

#include "neuroloop/core/error.hpp"

namespace neuroloop::motor {

/// One clip: `key` is the sound's name (a keyframe's `sound:`) or the text an actor says.
struct sound_clip_spec {
    std::string key;
    std::string file;     ///< a WAV file, resolved against the sound file's folder
    double offset_s = 0;  ///< from the event's time to the clip's start; negative: before it
    double gain = 1;
    core::source_loc loc;
};

struct sound_bank_spec {
    std::string file;  ///< the sound file, as resolved
    int sample_rate_hz = 22050;
    core::source_loc rate_loc;
    std::vector<sound_clip_spec> sounds;  ///< played by events.csv's `sound` rows
    std::vector<sound_clip_spec> speech;  ///< played by an actor's `say` rows
};

}  // namespace neuroloop::motor
