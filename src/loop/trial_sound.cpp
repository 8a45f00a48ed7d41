#include "trial_sound.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace neuroloop::loop {

const sound_library::clip* sound_library::find(std::string_view source, std::string_view event, std::string_view detail) const {
    const bool speech = event == "say" && source.starts_with("actor.");
    const auto it = std::find_if(clips.begin(), clips.end(), [&](const clip& c) {
        return c.key == detail && (speech ? c.source.empty() : c.source == source);
    });
    return it == clips.end() ? nullptr : &*it;
}

std::shared_ptr<const sound_library> load_sounds(const scenario::scenario_spec& spec) {
    auto lib = std::make_shared<sound_library>();
    for (const auto& program : spec.motor) {
        if (!program.motions.sounds) continue;
        const auto& bank = *program.motions.sounds;
        if (lib->rate_hz && bank.sample_rate_hz != lib->rate_hz)
            throw core::input_error(bank.rate_loc, fmt::format("sample_rate_hz {} differs from {}'s {}", bank.sample_rate_hz, lib->files.front(), lib->rate_hz),
                                    "one sample rate for the sounds of a scene");
        lib->rate_hz = bank.sample_rate_hz;
        lib->files.push_back(bank.file);
        const auto load = [&](const motor::sound_clip_spec& c, std::string source) {
            sound_library::clip clip{std::move(source), c.key, {}, c.offset_s, c.gain};
            try {
                clip.pcm = io::read_wav(c.file);
            } catch (const std::runtime_error& e) {
                throw core::input_error(c.loc, e.what(), fmt::format("a WAV file of mono 16-bit PCM at {} Hz", bank.sample_rate_hz));
            }
            if (clip.pcm.rate_hz != bank.sample_rate_hz)
                throw core::input_error(c.loc, fmt::format("{} is sampled at {} Hz", c.file, clip.pcm.rate_hz), fmt::format("the sound file's sample_rate_hz, {}", bank.sample_rate_hz));
            lib->clips.push_back(std::move(clip));
        };
        for (const auto& c : bank.sounds) load(c, "motor." + program.name);
        for (const auto& c : bank.speech) load(c, "");
    }
    return lib->rate_hz ? lib : nullptr;
}

std::optional<std::string> trial_sound::note(double t_ms, std::string_view source, std::string_view event, std::string_view detail) {
    const bool speech = event == "say" && source.starts_with("actor.");
    if (event != "sound" && !speech) return std::nullopt;
    if (const auto* c = library_->find(source, event, detail)) {
        cues_.push_back({t_ms / 1000 + c->offset_s, &c->pcm, c->gain});
        return std::nullopt;
    }
    std::string key = fmt::format("{} {}", source, detail);
    if (std::find(warned_.begin(), warned_.end(), key) != warned_.end()) return std::nullopt;
    warned_.push_back(std::move(key));
    return speech ? fmt::format("{} says '{}', which no sound file's speech.texts lists: the video is silent there (tools/make_dog_sounds.py speaks the texts listed)", source, detail)
                  : fmt::format("{} plays sound '{}', which its motor file's sound file does not list: the video is silent there", source, detail);
}

io::pcm trial_sound::mix(double t0_s, double length_s) const {
    std::vector<io::audio_cue> shifted(cues_);
    for (auto& c : shifted) c.t_s -= t0_s;
    return io::mix(shifted, library_->rate_hz, length_s);
}

}  // namespace neuroloop::loop
