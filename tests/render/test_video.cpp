// video.mp4 through the CLI: it opens with the expected frame count and size, carries the raster
// strip when there is a brain, an interrupted run still leaves a playable file, a killed one a
// part file that plays up to about where it was killed, and a size no encoder takes is refused.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "../test_util.hpp"

namespace neuroloop::test {

namespace {
struct video_stats {
    int frames = 0, width = 0, height = 0;
};

// counts frames by decoding them: the container's own count can be missing or estimated
video_stats decode(const std::string& file) {
    cv::VideoCapture in(file);
    video_stats s;
    if (!in.isOpened()) return s;
    cv::Mat f;
    while (in.read(f)) {
        ++s.frames;
        s.width = f.cols, s.height = f.rows;
    }
    return s;
}

nlohmann::json summary(const std::string& dir) { return nlohmann::json::parse(read_file(dir + "/summary.json")); }
}  // namespace

TEST(Video, a_robot_scene_films_every_frame_at_the_observer_rate) {
    temp_dir d;
    ASSERT_EQ(run_neuroloop("run " + source("scenes/dog_stand.yaml") + " --duration-s 2 --out " + d / "r").status, 0);
    const auto s = summary(d / "r");
    ASSERT_FALSE(s["video"].is_null());
    const std::string file = d / "r" + "/" + s["video"]["file"].get<std::string>();
    const video_stats v = decode(file);
    EXPECT_EQ(v.frames, 50);  // 2 s at 25 frames/s
    EXPECT_EQ(v.width, 640);
    EXPECT_EQ(v.height, 480);  // no brain: no raster strip
    EXPECT_EQ(s["video"]["frames"].get<int>(), 50);
    EXPECT_EQ(s["video"]["dropped_frames"].get<int>(), 0);
    EXPECT_FALSE(std::filesystem::exists(d / "r" + "/video.part.mp4"));
}

TEST(Video, no_video_means_no_file) {
    temp_dir d;
    ASSERT_EQ(run_neuroloop("run " + source("scenes/dog_stand.yaml") + " --duration-s 0.2 --no-video --out " + d / "r").status, 0);
    EXPECT_TRUE(summary(d / "r")["video"].is_null());
    EXPECT_FALSE(std::filesystem::exists(d / "r" + "/video.mp4"));
}

TEST(Video, an_interrupted_run_leaves_a_playable_video) {
    temp_dir d;
    const std::string scene = source("scenes/dog_motions.yaml"), out = d / "r";
    const pid_t pid = start_neuroloop({"run", scene, "--out", out});
    ASSERT_GE(pid, 0);
    // interrupt a while after the trial has started, however slow the machine is today
    for (int waited = 0; waited < 600 && !std::filesystem::exists(out + "/video.part.mp4"); ++waited)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const auto s = summary(out);
    ASSERT_TRUE(s["interrupted"].get<bool>());
    const video_stats v = decode(out + "/" + s["video"]["file"].get<std::string>());
    EXPECT_GE(v.frames, 2);
    EXPECT_EQ(v.frames, s["video"]["frames"].get<int>());
    // one frame per 40 ms of simulated time, up to where it stopped
    EXPECT_NEAR(v.frames, s["simulated_s"].get<double>() * 25, 1.0);
}

TEST(Video, a_killed_run_leaves_a_part_file_whose_frames_play) {
    temp_dir d;
    const std::string scene = source("scenes/dog_motions.yaml"), out = d / "r", part = out + "/video.part.mp4";
    const pid_t pid = start_neuroloop({"run", scene, "--out", out});
    ASSERT_GE(pid, 0);
    // kill once a few seconds of film are on disk, however slow the machine is today
    const auto bytes = [&] { return std::filesystem::exists(part) ? std::filesystem::file_size(part) : 0; };
    for (int waited = 0; waited < 1200 && bytes() < 120000; ++waited) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status));
    const video_stats v = decode(part);
    // fragments of one second each: all but the last are complete, so at least two seconds play
    EXPECT_GE(v.frames, 50);
    EXPECT_EQ(v.width, 640);
}

TEST(Video, a_video_larger_than_the_encoder_takes_is_a_located_input_error) {
    // at 8192 x 8192 H.264 failed, MJPG wrote every frame in vain, and summary.json counted
    // frames the file did not hold
    temp_dir d;
    const std::string scene = scene_variant(d, "dog_stand.yaml", {{"motor:", "cameras:\n  - {name: observer, width: 8192, height: 8192, rate_hz: 25}\nmotor:"}});
    for (const std::string command : {"check " + scene, "run " + scene + " --duration-s 0.1 --out " + d / "r"}) {
        const auto r = run_neuroloop(command);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find(scene + ":17:5: camera 'observer' films the video: a video of 8192 x 8192 pixels"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(std::filesystem::exists(d / "r/video.part.mp4"));
}

TEST(Video, a_video_the_disk_refuses_fails_the_run_and_counts_what_it_holds) {
    // a file size limit of 40 kB stands for a full disk: the video outgrows it, the CSVs (traces
    // every 5 s) do not
    temp_dir d;
    const std::string scene = scene_variant(d, "dog_stand.yaml", {{"trace_interval_ms: 10 ", "trace_interval_ms: 5000 "}}), out = d / "r";
    const auto r = run_command("bash -c 'ulimit -f 40; trap \"\" XFSZ; exec " + std::string(NEUROLOOP_BINARY) + " run " + scene + " --duration-s 8 --out " + out + "'");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("cannot write " + out + "/video.part.mp4"), std::string::npos) << r.output;
    const auto s = summary(out);
    EXPECT_EQ(s["status"], "failed");
    EXPECT_EQ(s["video"]["file"], "video.part.mp4");
    EXPECT_NE(s["video"]["error"].get<std::string>(), "");
    const int frames = s["video"]["frames"].get<int>();
    EXPECT_GT(frames, 0);
    EXPECT_EQ(frames + s["video"]["lost_frames"].get<int>(), 200);  // 8 s at 25 frames a second
    EXPECT_EQ(decode(out + "/video.part.mp4").frames, frames);
    EXPECT_TRUE(std::filesystem::exists(out + "/events.csv.part"));  // a failed run's outputs keep their part names
}

}  // namespace neuroloop::test
