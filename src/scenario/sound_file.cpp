// Sound files → motor::sound_bank_spec. The format is documented in models/aibo/README.md, "Sounds".
#include "neuroloop/scenario/motion_file.hpp"

#include "yaml_value.hpp"

namespace neuroloop::scenario {

namespace {
constexpr std::uintmax_t max_sound_bytes = std::uintmax_t{16} << 20;

motor::sound_clip_spec read_clip(const std::string& key, const yaml_value& v, const std::string& file, double gain) {
    motor::sound_clip_spec c;
    c.key = key;
    c.loc = v.loc();
    c.file = v.at("file").as_input_file(file, "sound", max_sound_bytes);
    c.offset_s = v.number("offset_s", 0, -10, 10);
    c.gain = v.number("gain", gain, 0, 16);
    v.finish();
    return c;
}
}  // namespace

motor::sound_bank_spec read_sound_file(const std::string& file, const source_loc& named_at) {
    const auto root = yaml_value::load_file(file, named_at, "sound file");
    if (!root.is_map()) root.fail("not a sound file", "a map with 'sample_rate_hz', 'sounds' and 'speech'");
    motor::sound_bank_spec b;
    b.file = file;
    const auto rate = root.at("sample_rate_hz");
    b.rate_loc = rate.loc();
    b.sample_rate_hz = static_cast<int>(rate.as_count(8000, 96000));
    if (const auto sounds = root.get("sounds"))
        for (const auto& [name, clip] : sounds->entries()) b.sounds.push_back(read_clip(name, clip, file, 1));
    if (const auto speech = root.get("speech")) {
        // the voice is the tool's (tools/make_dog_sounds.py): the engine plays the files it made
        speech->string("voice", "en");
        const double gain = speech->number("gain", 1, 0, 16);
        if (const auto texts = speech->get("texts"))
            for (const auto& [text, clip] : texts->entries()) {
                if (clip.is_scalar()) {
                    motor::sound_clip_spec c{text, clip.as_input_file(file, "sound", max_sound_bytes), 0, gain, clip.loc()};
                    b.speech.push_back(c);
                } else {
                    b.speech.push_back(read_clip(text, clip, file, gain));
                }
            }
        speech->finish();
    }
    root.finish();
    return b;
}

}  // namespace neuroloop::scenario
