#include "neuroloop/loop/sensing_bench.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "neuroloop/render/renderer.hpp"

namespace neuroloop::loop {

namespace {

using clock_type = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

world::transform at(double x, double y, double z) {
    world::transform t = world::transform::Identity();
    t.translation() = Eigen::Vector3d(x, y, z);
    return t;
}

// a simple sensor scene: the floor, a screen, a target ball and two LEDs
struct simple_scene {
    world::shape screen, ball, led;
    std::vector<world::visual> visuals;
    simple_scene() {
        screen.size = {0.02, 2, 1.5};
        ball.kind = world::shape_kind::sphere, ball.size.x() = 0.08;
        led.kind = world::shape_kind::sphere, led.size.x() = 0.02;
        visuals = {{&screen, at(2, 0, 0.75), {0.1f, 0.2f, 0.9f, 1}, false, nullptr},
                   {&ball, at(1.95, 0.3, 0.8), {0.1f, 0.9f, 0.2f, 1}, false, nullptr},
                   {&led, at(1.9, -0.5, 0.4), {1, 0.2f, 0.1f, 1}, true, nullptr},
                   {&led, at(1.9, 0.5, 0.4), {1, 0.2f, 0.1f, 1}, false, nullptr}};
    }
};

}  // namespace

std::vector<sensing_figure> measure_sensing(double seconds, int repeats) {
    std::vector<sensing_figure> out;
    render::renderer r;
    const simple_scene scene;
    for (const auto& [w, h] : {std::pair{128, 128}, std::pair{160, 160}, std::pair{320, 240}, std::pair{640, 480}}) {
        render::camera_view view;
        view.width = w, view.height = h, view.hfov_rad = 1.0;
        view.pose = at(0, 0, 0.5);
        cv::Mat img;
        r.render(scene.visuals, view, img);
        // a first estimate sets how many frames fill the time asked for
        const int frames = std::max(10, static_cast<int>(seconds * r.bare_fps(scene.visuals, view, 10)));
        std::vector<double> ours, bare;
        for (int k = 0; k < repeats; ++k) {
            bare.push_back(r.bare_fps(scene.visuals, view, frames));
            const auto t0 = clock_type::now();
            for (int i = 0; i < frames; ++i) r.render(scene.visuals, view, img);
            ours.push_back(frames / std::chrono::duration<double>(clock_type::now() - t0).count());
        }
        out.push_back({fmt::format("render {}x{}", w, h), "frames/s", median(ours), median(bare), "bare OSMesa"});
    }
    return out;
}

}  // namespace neuroloop::loop
