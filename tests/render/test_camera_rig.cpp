// The camera rig's pipelined path: cameras of different sizes rendered alternately through
// take/begin_render/finish_all give exactly the images each renders alone, the frames are
// drawn from what take() copied even when the world moves on meanwhile, begin_render() hands
// the work over instead of doing it, and sensors read each frame on the renderer's thread
// before it is delivered to them.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "loop/camera_rig.hpp"

namespace neuroloop::loop {
namespace {

// an actor walking from x = 3 m toward the cameras at 1 m/s, so the world looks different
// after it has been advanced
struct walking_actor {
    core::signal_bus bus;
    std::unique_ptr<world::world> w;
    walking_actor() {
        world::world_spec spec;
        world::object_spec actor;
        actor.name = "actor", actor.kind = "actor", actor.settings = {{"xyz_m", {"3 0 0", {}}}};
        actor.script = {{0, "walk_to", {{"x_m", {"1", {}}}, {"y_m", {"0", {}}}}, {}}};
        spec.objects.push_back(actor);
        w = std::make_unique<world::world>(spec, 1000, 1, bus);
        bus.publish();
    }
    void advance_to(core::tick t) {
        for (core::tick u = 1000; u <= t; u += 1000) w->advance(u, bus), bus.publish();
    }
};

render::camera_spec camera(const std::string& name, int width, int height, double rate_hz, std::array<double, 3> xyz) {
    render::camera_spec c;
    c.name = name, c.width = width, c.height = height, c.rate_hz = rate_hz, c.xyz_m = xyz, c.look_at_m = {2, 0, 0.8};
    return c;
}

const auto small = camera("small", 64, 48, 1000, {-0.5, -0.6, 1.2});
const auto big = camera("big", 320, 240, 500, {-0.5, 0.7, 1.0});

/// What `spec` sees of the world as it is, rendered by a rig of its own with no other size.
cv::Mat alone(const render::camera_spec& spec, const world::world& w) {
    camera_rig rig({spec}, w, 1000);
    rig.capture(0, w);
    return rig.image(0).clone();
}

bool identical(const cv::Mat& a, const cv::Mat& b) { return a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0; }

// notes each frame it reads and is delivered: when it was taken, on which thread, what it showed
struct noting_sensor final : sensor {
    std::vector<std::thread::id> read_on;
    std::string calls;
    std::vector<cv::Mat> read_frames, delivered_frames;
    void read(core::tick t, const cv::Mat& frame) override {
        read_on.push_back(std::this_thread::get_id());
        calls += fmt::format("read {}; ", t);
        read_frames.push_back(frame.clone());
    }
    void deliver(core::tick t, const cv::Mat& frame, core::signal_bus&) override {
        calls += fmt::format("deliver {}; ", t);
        delivered_frames.push_back(frame.clone());
    }
};

}  // namespace

TEST(camera_rig, alternating_sizes_render_what_each_size_renders_alone) {
    walking_actor scene;
    const cv::Mat small_alone = alone(small, *scene.w), big_alone = alone(big, *scene.w);
    ASSERT_FALSE(identical(small_alone, cv::Mat(small_alone.size(), CV_8UC3, small_alone.at<cv::Vec3b>(0, 0))));  // not blank
    camera_rig rig({small, big}, *scene.w, 1000);
    int big_frames = 0;
    for (core::tick t = 0; t < 6000; t += 1000) {
        rig.take(t, *scene.w);
        rig.begin_render();
        rig.finish_all();
        ASSERT_TRUE(rig.fresh(0));
        EXPECT_TRUE(identical(rig.image(0), small_alone)) << "small camera at t = " << t;
        if (!rig.fresh(1)) continue;
        ++big_frames;
        EXPECT_TRUE(identical(rig.image(1), big_alone)) << "big camera at t = " << t;
    }
    EXPECT_EQ(big_frames, 3);  // 500 Hz in 1 ms steps: every other step
}

TEST(camera_rig, frames_show_the_world_at_take_while_it_moves_on) {
    walking_actor scene;
    const cv::Mat before = alone(big, *scene.w);
    camera_rig rig({small, big}, *scene.w, 1000);
    rig.take(0, *scene.w);
    rig.begin_render();
    scene.advance_to(1'000'000);  // the actor walks 1 m while the frames render
    rig.finish_all();
    EXPECT_TRUE(identical(rig.image(1), before));
    EXPECT_FALSE(identical(alone(big, *scene.w), before));  // the walk is visible once taken
}

TEST(camera_rig, begin_render_returns_before_the_frames_are_drawn) {
    walking_actor scene;
    // eight 640x480 frames at once: tens of milliseconds of drawing
    std::vector<render::camera_spec> cams;
    for (int k = 0; k < 8; ++k) cams.push_back(camera("c" + std::to_string(k), 640, 480, 25, {-0.5, -0.1 * k, 1.0}));
    camera_rig rig(cams, *scene.w, 1000);
    rig.warm_up(*scene.w);
    // beside other tests this thread may lose its core between two clock readings: a begin_render
    // that drew the frames itself would take most of the time in every attempt, not in one
    std::string attempts;
    bool returned_at_once = false;
    for (core::tick t = 0; t < 3 * 40'000 && !returned_at_once; t += 40'000) {
        rig.take(t, *scene.w);
        const auto t0 = std::chrono::steady_clock::now();
        rig.begin_render();
        const auto t1 = std::chrono::steady_clock::now();
        rig.finish_all();
        const auto t2 = std::chrono::steady_clock::now();
        returned_at_once = t1 - t0 < (t2 - t0) / 10;
        attempts += fmt::format(" {:.4f} s of {:.4f} s;", std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t0).count());
    }
    EXPECT_TRUE(returned_at_once) << "begin_render took" << attempts;
    EXPECT_TRUE(identical(rig.image(3), alone(cams[3], *scene.w)));
}

// step's order (step.cpp): begin_render, the world moves, finish_render, sense, take. A 250 Hz and
// a 200 Hz eye on one lane: at 5 ms the 200 Hz frame replaces the 250 Hz one taken at 4 ms before
// its latency is up, which is then delivered a step early
TEST(camera_rig, sensors_read_each_frame_on_the_renderers_thread_before_it_is_delivered) {
    walking_actor scene;
    camera_rig rig({camera("a", 64, 48, 200, {-0.5, -0.6, 1.2}), camera("b", 80, 60, 250, {-0.5, 0.6, 1.2})}, *scene.w, 1000);
    noting_sensor a, b;
    rig.read_by(0, a), rig.read_by(1, b);
    core::signal_bus bus;
    const auto sense = [&] {
        if (rig.delivered(0)) a.deliver(rig.delivered_at(0), rig.image(0), bus);
        if (rig.delivered(1)) b.deliver(rig.delivered_at(1), rig.image(1), bus);
    };
    rig.take(0, *scene.w);
    for (core::tick t = 1000; t <= 20'000; t += 1000) {
        rig.begin_render();
        scene.w->advance(t, scene.bus), scene.bus.publish();
        rig.finish_render(t);
        sense();
        rig.take(t, *scene.w);
    }
    rig.begin_render();
    rig.finish_all();
    sense();
    EXPECT_EQ(a.calls, "read 0; deliver 0; read 5000; deliver 5000; read 10000; deliver 10000; read 15000; deliver 15000; read 20000; deliver 20000; ");
    EXPECT_EQ(b.calls, "read 0; deliver 0; read 4000; deliver 4000; read 8000; deliver 8000; read 12000; deliver 12000; read 16000; deliver 16000; "
                       "read 20000; deliver 20000; ");
    for (const auto* s : {&a, &b}) {
        ASSERT_EQ(s->read_frames.size(), s->delivered_frames.size());
        for (std::size_t k = 0; k < s->read_frames.size(); ++k) {
            EXPECT_NE(s->read_on[k], std::this_thread::get_id()) << "frame " << k << " was read on the loop's thread";
            EXPECT_TRUE(identical(s->read_frames[k], s->delivered_frames[k])) << "frame " << k << " changed between reading and delivery";
        }
        EXPECT_FALSE(identical(s->read_frames.front(), s->read_frames.back()));  // the actor walked: real frames, not one blank
    }
    EXPECT_GT(rig.reading_seconds(), 0);
}

}  // namespace neuroloop::loop
