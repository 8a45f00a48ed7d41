// video.mp4's sound track through the real executable: each bark of dog_motions starts in the
// decoded AAC track where events.csv and sounds.yaml put it, the track is silent where no sound
// is due, the video keeps every frame; the actor's words are spoken, a text without a sound
// warns; a scene whose motor file names no sound file gets no track; a bad clip is a located error.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "neuroloop/scenario/motion_file.hpp"

using namespace neuroloop::test;

namespace {
constexpr int rate_hz = 22050;

/// The file's first audio stream decoded by ffmpeg as mono 16-bit samples at rate_hz, scaled to ±1.
std::vector<double> decoded_sound(const temp_dir& d, const std::string& video) {
    const auto raw = d / "sound.raw";
    const auto r = run_command("ffmpeg -v error -y -i '" + video + "' -map 0:a:0 -f s16le -ac 1 -ar " + std::to_string(rate_hz) + " '" + raw + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    const std::string bytes = read_file(raw);
    std::vector<double> out(bytes.size() / 2);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto lo = static_cast<std::uint8_t>(bytes[2 * i]), hi = static_cast<std::uint8_t>(bytes[2 * i + 1]);
        out[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | hi << 8)) / 32768.0;
    }
    return out;
}

/// RMS over the 5 ms ending at each sample.
std::vector<double> envelope(const std::vector<double>& x) {
    constexpr std::size_t w = rate_hz / 200;
    std::vector<double> e(x.size());
    double sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sum += x[i] * x[i] - (i >= w ? x[i - w] * x[i - w] : 0);
        e[i] = std::sqrt(std::max(0.0, sum) / w);
    }
    return e;
}

/// Times [s] where the envelope rises through `threshold`.
std::vector<double> onsets(const std::vector<double>& env, double threshold) {
    std::vector<double> t;
    for (std::size_t i = 1; i < env.size(); ++i)
        if (env[i] >= threshold && env[i - 1] < threshold) t.push_back(static_cast<double>(i) / rate_hz);
    return t;
}

double loudest(const std::vector<double>& env, double from_s, double to_s) {
    double m = 0;
    for (auto i = static_cast<std::size_t>(std::max(0.0, from_s) * rate_hz); i < std::min(env.size(), static_cast<std::size_t>(to_s * rate_hz)); ++i) m = std::max(m, env[i]);
    return m;
}

/// events.csv's rows with this event and detail: their times [s].
std::vector<double> event_times(const std::string& dir, const std::string& event, const std::string& detail) {
    std::vector<double> t;
    std::istringstream in(read_file(dir + "/events.csv"));
    std::string line;
    while (std::getline(in, line))
        if (line.find("," + event + "," + detail) != std::string::npos && line.ends_with("," + detail)) t.push_back(std::stod(line) / 1000);
    return t;
}

std::size_t video_packets(const std::string& video) {
    const auto r = run_command("ffprobe -v error -select_streams v:0 -count_packets -show_entries stream=nb_read_packets -of csv=p=0 '" + video + "'");
    return std::stoul(r.output);
}

std::string stream_kinds(const std::string& video) {
    return run_command("ffprobe -v error -show_entries stream=codec_type -of csv=p=0 '" + video + "'").output;
}

nlohmann::json summary_of(const std::string& dir) { return nlohmann::json::parse(read_file(dir + "/summary.json")); }

double clip_offset_s(const std::string& name) {
    const auto bank = neuroloop::scenario::read_sound_file(source("models/aibo/sounds/sounds.yaml"), {});
    for (const auto& c : bank.sounds)
        if (c.key == name) return c.offset_s;
    ADD_FAILURE() << "sounds.yaml has no " << name;
    return 0;
}
}  // namespace

TEST(VideoSound, barks_start_where_events_csv_puts_them_and_silence_elsewhere) {
    temp_dir d;
    const auto out = d / "run";
    // sit_bark from 3 s: the barks at 5.4 and 6.7 s
    const auto r = run_neuroloop("run " + source("scenes/dog_motions.yaml") + " --duration-s 7 --out " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    const auto summary = summary_of(out);
    const auto& video = summary["video"];
    ASSERT_TRUE(video["sound"].get<bool>());
    EXPECT_EQ(stream_kinds(out + "/video.mp4"), "video\naudio\n");
    // every frame is still in the file: 7 s of the 25 Hz observer
    EXPECT_EQ(video["frames"].get<std::size_t>(), 175u);
    EXPECT_EQ(video_packets(out + "/video.mp4"), 175u);

    const auto barks = event_times(out, "sound", "bark");
    ASSERT_EQ(barks.size(), 2u);
    const double start_s = video["start_s"].get<double>(), offset_s = clip_offset_s("bark");
    const auto env = envelope(decoded_sound(d, out + "/video.mp4"));
    EXPECT_NEAR(static_cast<double>(env.size()) / rate_hz, 7.0, 0.05);
    const auto heard = onsets(env, 0.05);
    std::vector<double> bark_onsets;  // a bark's envelope may cross the threshold more than once
    for (const double t : heard)
        if (bark_onsets.empty() || t - bark_onsets.back() > 0.5) bark_onsets.push_back(t);
    ASSERT_EQ(bark_onsets.size(), 2u);
    for (std::size_t i = 0; i < barks.size(); ++i) {
        const double due = barks[i] + offset_s - start_s;  // in the file's time
        // within 20 ms, tighter than the 50 ms asked: an AAC encoder's priming (1024 samples, 46 ms)
        // or the first frame's time (40 ms) left uncorrected would fail it
        EXPECT_NEAR(bark_onsets[i], due, 0.02) << "bark " << i;
        std::cout << "bark " << i << ": event " << barks[i] << " s, heard at " << bark_onsets[i] + start_s << " s of the trial, error "
                  << 1000 * (bark_onsets[i] - due) << " ms\n";
    }
    // silent (below -60 dB) before the first bark and between the barks (a bark lasts 0.28 s)
    const double bark_s = 0.28;
    EXPECT_LT(loudest(env, 0, bark_onsets[0] - 0.06), 1e-3);
    EXPECT_LT(loudest(env, bark_onsets[0] + bark_s + 0.06, bark_onsets[1] - 0.06), 1e-3);
    EXPECT_GT(loudest(env, bark_onsets[0], bark_onsets[0] + bark_s), 0.2);
}

TEST(VideoSound, the_actor_speaks_listed_texts_and_warns_about_others) {
    temp_dir d;
    const auto scene = scene_variant(d, "dog_motions.yaml",
                                     {{"duration_s: 35", "duration_s: 2.5"},
                                      {"    - {name: floor, kind: ground}",
                                       "    - {name: floor, kind: ground}\n"
                                       "    - name: actor\n"
                                       "      kind: actor\n"
                                       "      xyz_m: \"1.5 0 0\"\n"
                                       "      script:\n"
                                       "        - {at_s: 0.5, do: say, text: good dog}\n"
                                       "        - {at_s: 1.5, do: say, text: sit down at once}\n"
                                       "        - {at_s: 2.0, do: say, text: sit down at once}"}});
    const auto out = d / "run";
    const auto r = run_neuroloop("run " + scene + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string events = read_file(out + "/events.csv");
    // one warning for the text without a sound, at the time it is first said
    EXPECT_NE(events.find("1500.000,video,warning,\"actor.actor says 'sit down at once', which no sound file's speech.texts lists"), std::string::npos) << events;
    EXPECT_EQ(events.find("2000.000,video,warning"), std::string::npos) << events;
    const auto said = event_times(out, "say", "good dog");
    ASSERT_EQ(said.size(), 1u);
    const auto env = envelope(decoded_sound(d, out + "/video.mp4"));
    const double start_s = summary_of(out)["video"]["start_s"].get<double>();
    const auto heard = onsets(env, 0.02);
    ASSERT_FALSE(heard.empty());
    EXPECT_NEAR(heard.front(), said[0] - start_s, 0.02);
    EXPECT_LT(loudest(env, 1.45 - start_s, 2.5 - start_s), 1e-3) << "the unlisted text is silent";
}

TEST(VideoSound, a_motor_file_without_sounds_gives_a_video_without_a_track) {
    temp_dir d;
    std::string motions = read_file(source("models/aibo/motions.yaml"));
    const auto at = motions.find("sounds: sounds/sounds.yaml");
    ASSERT_NE(at, std::string::npos);
    motions.erase(at, motions.find('\n', at) - at);
    const auto file = d.file("motions.yaml", motions);
    const auto scene = scene_variant(d, "dog_motions.yaml", {{"duration_s: 35", "duration_s: 1"}, {source("models/aibo/motions.yaml"), file}});
    const auto out = d / "run";
    const auto r = run_neuroloop("run " + scene + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(stream_kinds(out + "/video.mp4"), "video\n");
    EXPECT_FALSE(summary_of(out)["video"]["sound"].get<bool>());
}

TEST(VideoSound, a_clip_that_is_not_mono_16_bit_is_a_located_error) {
    temp_dir d;
    // a stereo WAV where bark.wav should be
    const auto stereo = d / "bark.wav";
    const auto made = run_command("sox -n -r 22050 -c 2 -b 16 '" + stereo + "' synth 0.1 sine 440");
    ASSERT_EQ(made.status, 0) << made.output;
    std::string bank = read_file(source("models/aibo/sounds/sounds.yaml"));
    for (const auto* f : {"growl.wav", "breathe.wav", "say_good_dog.wav", "say_bad_dog.wav"}) {
        const auto p = bank.find(f);
        ASSERT_NE(p, std::string::npos) << f;
        bank.replace(p, std::string(f).size(), source("models/aibo/sounds/") + f);
    }
    const auto sounds = d.file("sounds.yaml", bank);
    std::string motions = read_file(source("models/aibo/motions.yaml"));
    motions.replace(motions.find("sounds: sounds/sounds.yaml"), 26, "sounds: " + sounds);
    const auto file = d.file("motions.yaml", motions);
    const auto scene = scene_variant(d, "dog_motions.yaml", {{"duration_s: 35", "duration_s: 1"}, {source("models/aibo/motions.yaml"), file}});
    const auto r = run_neuroloop("run " + scene + " --out " + d / "run");
    EXPECT_EQ(r.status, 2) << r.output;
    const int line = 1 + static_cast<int>(std::count(bank.begin(), bank.begin() + static_cast<long>(bank.find("bark: {")), '\n'));
    EXPECT_NE(r.output.find(sounds + ":" + std::to_string(line) + ":"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("expected a WAV file of mono 16-bit PCM"), std::string::npos) << r.output;
}
