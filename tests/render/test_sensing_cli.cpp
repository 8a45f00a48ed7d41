// Sensing end to end through the CLI: a rendered 300 Hz LED seen by the DVS gives a burst at
// each of its 600 transitions a second, in the half of the field where it is, recorded in
// dvs_events.csv; a colour blob follows a rendered target.
#include <cmath>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "../test_util.hpp"

namespace neuroloop::test {


TEST(SensingCli, a_300_hz_led_gives_600_bursts_a_second_on_its_side) {
    temp_dir d;
    const auto scene = d.file("leds.yaml", R"(duration_s: 0.5
trace_interval_ms: 1
world:
  objects:
    - {name: left, kind: blinker, frequency_hz: 300, xyz_m: "1 0.25 0.5", radius_m: 0.03}
    - {name: right, kind: blinker, frequency_hz: 300, duty: 0, xyz_m: "1 -0.25 0.5", radius_m: 0.03}
cameras:
  - {name: dvs, xyz_m: [0, 0, 0.5], look_at_m: [1, 0, 0.5], width: 128, height: 128, fov_deg: 60, rate_hz: 1000, floor: false}
sensors:
  - {name: dvs, kind: dvs, camera: dvs, record: true}
)");
    const auto r = run_neuroloop("run " + scene + " --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    std::istringstream events(read_file(d / "r" + "/dvs_events.csv"));
    std::string line;
    std::getline(events, line);
    EXPECT_EQ(line, "x,y,t_us,p");
    std::map<long, int> on_frames, off_frames;  // events per frame interval
    std::size_t n = 0, in_left_half = 0;
    while (std::getline(events, line)) {
        int x, y, p;
        long t;
        ASSERT_EQ(std::sscanf(line.c_str(), "%d,%d,%ld,%d", &x, &y, &t, &p), 4) << line;
        ++n;
        in_left_half += x < 64;
        ++(p > 0 ? on_frames : off_frames)[(t + 999) / 1000];  // the frame interval it fell in
    }
    ASSERT_GT(n, 100u);
    EXPECT_GT(static_cast<double>(in_left_half) / static_cast<double>(n), 0.99);
    // a burst is a frame interval with many events of one polarity; leak and shot noise add the
    // odd lone event. 0.5 s: 150 on- and 150 off-transitions
    const auto bursts = [](const std::map<long, int>& frames) {
        int b = 0;
        for (const auto& [frame, count] : frames) b += count >= 10;
        return b;
    };
    EXPECT_NEAR(bursts(on_frames), 150, 3);
    EXPECT_NEAR(bursts(off_frames), 150, 3);
    auto t = read_traces(d / "r");
    double alpha = 0;
    int frames_with_bursts = 0;
    for (const auto& [ms, count] : t["sense.dvs.events"])
        if (count >= 10) alpha += t["sense.dvs.alpha_left"][ms], ++frames_with_bursts;
    EXPECT_GT(alpha / frames_with_bursts, 0.99);
}

TEST(SensingCli, a_colour_blob_follows_a_rendered_target) {
    temp_dir d;
    const auto scene = d.file("ball.yaml", R"(duration_s: 2
trace_interval_ms: 1
world:
  objects:
    - {name: screen, kind: box, size_m: "0.02 3 2", xyz_m: "2.05 0 1", colour: "0.1 0.2 0.9"}
    - {name: ball, kind: oscillator, axis: y, amplitude_m: 0.5, frequency_hz: 0.5, xyz_m: "2 0 1", radius_m: 0.08}
cameras:
  - {name: eye, xyz_m: [0, 0, 1], look_at_m: [2, 0, 1], width: 320, height: 240, fov_deg: 60, rate_hz: 50}
sensors:
  - {name: ball, kind: colour_blob, camera: eye, hue_lo_deg: 90, hue_hi_deg: 150}
)");
    ASSERT_EQ(run_neuroloop("run " + scene + " --no-video --out " + d / "r").status, 0);
    auto t = read_traces(d / "r");
    int checked = 0;
    for (const auto& [ms, y] : t["world.ball.pos.y"]) {
        // frames at 50 Hz; the frame taken at ms reaches the sensor's signals after the camera's
        // latency, 5 ms (its frame period, capped), and holds until the next frame's arrives
        if (ms < 100 || ms % 20 != 0 || ms + 24 > 2000) continue;
        for (const long later : {5, 24}) {
            ASSERT_EQ(t["sense.ball.found"][ms + later], 1) << ms;
            const double expected = std::atan2(y, 2.0) * 180 / M_PI;  // +y is to the left
            EXPECT_NEAR(t["sense.ball.angle_x_deg"][ms + later], expected, 0.5) << ms << " + " << later;
        }
        // and not before: 4 ms after the frame, the sensor still shows the one 20 ms earlier
        EXPECT_NEAR(t["sense.ball.angle_x_deg"][ms + 4], std::atan2(t["world.ball.pos.y"][ms - 20], 2.0) * 180 / M_PI, 0.5) << ms;
        ++checked;
    }
    EXPECT_GT(checked, 80);
}

}  // namespace neuroloop::test

#include "bar_video.hpp"

namespace neuroloop::test {

TEST(SensingCli, live_video_replaces_the_robots_camera) {
    // 2 s of vertical bars moving sideways, then 2 s of horizontal bars moving up and down, at
    // the camera's 10 frames a second: the Gabor bank must see the switch
    temp_dir d;
    const std::string video = d / "bars.avi";
    ASSERT_TRUE(write_bar_video(video, 10, {{bars::vertical, 20}, {bars::horizontal, 20}}));
    const auto scene = d.file("live.yaml", "duration_s: 4\ntrace_interval_ms: 100\nworld:\n  robots:\n    - {name: dog, urdf: " + source("models/aibo/aibo.urdf") +
                                               ", xyz_m: [0, 0, 0.175]}\n  objects:\n    - {name: floor, kind: ground}\n"
                                               "cameras:\n  - {name: nose, robot: dog, link: nose_camera, width: 160, height: 160, rate_hz: 10}\n"
                                               "sensors:\n  - {name: v1, kind: gabor, camera: nose}\n");
    const auto r = run_neuroloop("run " + scene + " --no-video --camera " + video + " --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    auto t = read_traces(d / "r");
    double v_first = 0, h_first = 0, v_second = 0, h_second = 0;
    for (long ms = 300; ms <= 1900; ms += 100) v_first += t["sense.v1.energy.vertical"][ms], h_first += t["sense.v1.energy.horizontal"][ms];
    for (long ms = 2300; ms <= 3900; ms += 100) v_second += t["sense.v1.energy.vertical"][ms], h_second += t["sense.v1.energy.horizontal"][ms];
    EXPECT_GT(v_first, 3 * h_first);
    EXPECT_GT(h_second, 3 * v_second);
    EXPECT_EQ(run_neuroloop("run " + scene + " --camera nowhere.avi --out " + d / "bad").status, 2);
}

}  // namespace neuroloop::test
