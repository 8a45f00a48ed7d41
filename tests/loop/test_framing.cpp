// The observer frames the robot: followed through a run of the dog's and the snakes' scenes (the
// default observer's, and snake_pursuit's placed one), the robot's projected bounds span at least
// a quarter of the frame's height and the robot-eye inset never lies over them. A DVS eye's inset shows its events, ON and OFF in their
// colours, in the decoded video.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <opencv2/videoio.hpp>

#include "../test_util.hpp"
#include "loop/trial_parts.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::test {

namespace {
struct framing {
    int frames = 0;
    double min_height_fraction = 1;
    int overlaps = 0;
    double max_off_centre = 0;  ///< of the robot's bounds [px]
    Eigen::Vector3d first_eye, last_eye;
};

// Steps the scene as a run does, its video attached, and measures each filmed frame.
framing film(const std::string& scene, double duration_s, const temp_dir& d, const std::string& file = "") {
    const auto spec = scenario::read_scenario(file.empty() ? source("scenes/" + scene) : file);
    loop::trial_state s(loop::build_trial(spec, {.duration_s = duration_s, .seed = {}, .video = true}), 2);
    auto& p = s.engine();
    EXPECT_TRUE(p.observer && p.inset);
    if (!p.observer || !p.inset) return {};
    std::filesystem::create_directories(d / scene);
    loop::trial_video video(d / scene, *p.rig, *p.observer, p.inset, p.model->brain, nullptr, false, true);
    p.out.video = &video;
    framing f;
    const double height = p.rig->spec(*p.observer).height;
    for (std::uint64_t k = 0; k < p.model->n_steps; ++k) {
        EXPECT_FALSE(step(s));
        if (!p.rig->delivered(*p.observer)) continue;
        ++f.frames;
        const auto& box = p.rig->robot_box(*p.observer);
        if (f.frames == 1) f.first_eye = p.rig->view(*p.observer).pose.translation();
        f.last_eye = p.rig->view(*p.observer).pose.translation();
        if (box) f.max_off_centre = std::max(f.max_off_centre, std::hypot(box->x + box->width / 2 - 320, box->y + box->height / 2 - 240));
        f.min_height_fraction = std::min(f.min_height_fraction, box ? box->height / height : 0.0);
        if (box && (cv::Rect2d(video.inset_rect()) & *box).area() > 0) ++f.overlaps;
    }
    p.out.video = nullptr;
    video.close();
    return f;
}
}  // namespace

TEST(Framing, the_observer_keeps_the_dog_and_the_snakes_large_and_clear_of_the_inset) {
    temp_dir d;
    // the dog lies, stands and sits in the first seconds; the snake slithers off towards its LED
    for (const auto& [scene, seconds] : {std::pair{"vnr_dog.yaml", 6.0}, {"snake_slither.yaml", 6.0}, {"snake_headturn.yaml", 3.0}, {"snake_pursuit.yaml", 3.0}}) {
        const auto f = film(scene, seconds, d);
        EXPECT_GE(f.frames, static_cast<int>(seconds * 25) - 1) << scene;
        EXPECT_GE(f.min_height_fraction, 0.25) << scene;
        EXPECT_EQ(f.overlaps, 0) << scene;
        std::printf("%s: the robot spans at least %.2f of the frame height over %d frames\n", scene, f.min_height_fraction, f.frames);
    }
}

TEST(Framing, a_dvs_inset_shows_on_and_off_events_in_their_colours) {
    temp_dir d;
    const auto r = run_neuroloop("run " + source("scenes/snake_headturn.yaml") + " --duration-s 1 --out " + d / "r");
    ASSERT_EQ(r.status, 0) << r.output;
    cv::VideoCapture in(d / "r/video.mp4", cv::CAP_FFMPEG);
    ASSERT_TRUE(in.isOpened());
    cv::Mat frame;
    int on = 0, off = 0, grey = 0, frames = 0;
    while (in.read(frame)) {
        if (++frames < 10) continue;  // after the first events
        // the inset is a quarter of the observer's 480 rows, framed in white, in some corner
        for (int c = 0; c < 4; ++c) {
            const auto rect = io::inset_rect({640, 480}, {128, 128}, c);
            const cv::Mat roi = frame(rect);
            int g = 0, n_on = 0, n_off = 0;
            for (int y = 4; y < roi.rows - 4; ++y)
                for (int x = 4; x < roi.cols - 4; ++x) {
                    const auto v = roi.at<cv::Vec3b>(y, x);
                    const int b = v[0], gr = v[1], rd = v[2];
                    g += std::abs(b - 40) < 16 && std::abs(gr - 40) < 16 && std::abs(rd - 40) < 16;
                    n_on += gr > 150 && rd < 120 && b < 120;
                    n_off += rd > 150 && gr < 120 && b < 120;
                }
            // the inset's corner: mostly the grey of no events
            if (g < roi.total() / 2) continue;
            grey += g, on += n_on, off += n_off;
        }
    }
    EXPECT_GT(frames, 20);
    EXPECT_GT(grey, 0) << "no inset on a grey ground";
    EXPECT_GT(on, 50) << "no ON events drawn";
    EXPECT_GT(off, 50) << "no OFF events drawn";
}

}  // namespace neuroloop::test

namespace neuroloop::test {

TEST(Framing, a_placed_observer_that_follows_a_robot_moves_with_it) {
    temp_dir d;
    const std::string observer = "  - {name: observer, xyz_m: [-1.0, -1.0, 1.3], look_at_m: [0, 0, 0], width: 640, height: 480, follow: snake, follow_lag_s: 0.5}\n";
    const auto scene = scene_variant(d, "snake_slither.yaml", {{"cameras:\n", "cameras:\n" + observer}, {"video: {inset: dvs}", "video: {camera: observer, inset: dvs}"}});
    const auto f = film("slither_followed", 6, d, scene);
    std::printf("followed: the camera moved %.3f m, the robot's centre at most %.0f px off the frame's\n", (f.last_eye - f.first_eye).norm(), f.max_off_centre);
    EXPECT_GT((f.last_eye - f.first_eye).norm(), 0.1);
    EXPECT_LT(f.max_off_centre, 80);
    EXPECT_EQ(f.overlaps, 0);
}

TEST(Framing, following_a_robot_the_scene_lacks_is_a_located_error) {
    temp_dir d;
    const auto scene = scene_variant(d, "snake_slither.yaml", {{"cameras:\n", "cameras:\n  - {name: observer, follow: cat}\n"}});
    const auto r = run_neuroloop("run " + scene + " --duration-s 0.01 --out " + d / "r");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(scene + ":25:5: camera 'observer': no robot 'cat' to follow"), std::string::npos) << r.output;
}

}  // namespace neuroloop::test
