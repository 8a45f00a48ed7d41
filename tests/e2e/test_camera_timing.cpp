// --camera plays a file by its own timestamps, whatever the camera's rate: files at 10, 25 and
// 30 frames a second whose frames carry their number are filmed by the 10 Hz camera they feed,
// and each filmed frame must be the file's latest one stamped at or before its time; and seed
// 000's dog, shown a 30 fps video, switches its behaviour within 300 ms of the video's switches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "../render/bar_video.hpp"
#include "../render/frame_code.hpp"
#include "../test_util.hpp"
#include "dog_events.hpp"

namespace neuroloop::test {

namespace {
// clear of the video's labels (top left) and robot-eye inset (bottom left): eight blocks of
// 40 x 40 pixels in the lower right quarter of a 320 x 160 frame
const frame_code numbers{{160, 80, 160, 80}, 4, 2};

std::string write_numbered_video(const temp_dir& d, double fps, int frames) {
    const std::string path = d / fmt::format("numbered_{}.avi", fps);
    cv::VideoWriter out(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, {320, 160});
    if (!out.isOpened()) return {};
    for (int k = 0; k < frames; ++k) out.write(numbers.frame({320, 160}, k));
    return path;
}
}  // namespace

TEST(CameraTiming, files_at_10_25_and_30_fps_are_seen_at_their_own_timing) {
    temp_dir d;
    // the dog's nose camera at 10 Hz is what the video films, so video frame j is what the
    // camera saw at (j + 1) / 10 s
    const std::string scene = scene_variant(d, "dog_stand.yaml", {{"motor:", "cameras:\n  - {name: nose, robot: dog, link: nose_camera, width: 320, height: 160, rate_hz: 10}\n"
                                                                               "video: {camera: nose}\nmotor:"}});
    for (const double fps : {10.0, 25.0, 30.0}) {
        const int frames = static_cast<int>(fps * 2.5);
        const std::string file = write_numbered_video(d, fps, frames);
        ASSERT_FALSE(file.empty());
        const std::string out = d / fmt::format("run_{}", fps);
        const auto r = run_neuroloop("run " + scene + " --duration-s 3 --camera nose=" + file + " --out " + out);
        ASSERT_EQ(r.status, 0) << r.output;
        const auto summary = nlohmann::json::parse(read_file(out + "/summary.json"));
        cv::VideoCapture in(out + "/" + summary["video"]["file"].get<std::string>(), cv::CAP_FFMPEG);
        ASSERT_TRUE(in.isOpened());
        cv::Mat f;
        int j = 0;
        for (; in.read(f); ++j) {
            const double t = (j + 1) / 10.0;
            // the file ends at 2.5 s and its last frame stays
            const int expected = std::min(frames - 1, static_cast<int>(std::floor(t * fps + 1e-9)));
            EXPECT_EQ(numbers.read(f), expected) << fps << " fps file, camera frame at " << t << " s";
        }
        EXPECT_EQ(j, 30) << fps << " fps";
    }
}

TEST(CameraTiming, the_dog_follows_a_30_fps_video_within_300_ms) {
    // two-second segments at 30 frames a second, read by the 10 Hz nose camera (played at the
    // camera's rate, the video took three times as long): vertical motion makes the dog sit and
    // bark, horizontal motion stand and wag; stillness makes it lie and growl once nothing has
    // dominated for the scene's idle_ms of 600 ms
    temp_dir d;
    const std::string video = d / "actor.avi";
    ASSERT_TRUE(write_bar_video(video, 30, {{bars::vertical, 60}, {bars::still, 60}, {bars::horizontal, 60}, {bars::still, 60}, {bars::vertical, 60}}));
    ASSERT_EQ(run_neuroloop("run " + source("scenes/vnr_dog.yaml") + " --duration-s 10 --no-video --camera nose=" + video + " --out " + d / "r").status, 0);
    const trial_events e = parse_dog_events(read_file(d / "r" + "/events.csv"));
    const struct {
        double from_ms;
        const char* behaviour;
        double allowed_ms;
    } segments[] = {{0, "sit_bark", 300}, {2000, "lie_growl", 600 + 300}, {4000, "stand_wag_breathe", 300}, {6000, "lie_growl", 600 + 300}, {8000, "sit_bark", 300}};
    for (const auto& s : segments) {
        // after the first step, where the motion program starts in its initial pose
        const auto started = e.behaviour.upper_bound(s.from_ms + 1);
        ASSERT_NE(started, e.behaviour.end()) << "nothing began after " << s.from_ms << " ms";
        EXPECT_EQ(started->second, s.behaviour) << "the first behaviour after " << s.from_ms << " ms";
        EXPECT_LE(started->first - s.from_ms, s.allowed_ms) << s.behaviour << " after the segment at " << s.from_ms << " ms";
        // and it holds to the segment's end
        EXPECT_GT(e.fraction(s.behaviour, started->first, s.from_ms + 2000), 0.95) << s.behaviour << " from " << started->first << " ms";
    }
}

}  // namespace neuroloop::test
