#include "sensing_bench.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "neuroloop/render/renderer.hpp"
#include "neuroloop/sense/gabor_bank.hpp"
#include "sensing_reference.hpp"
#include "median.hpp"

namespace neuroloop::app {

namespace {

using clock_type = std::chrono::steady_clock;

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

/// Calls f() for about `seconds` in each of `repeats` runs; the median rate per second.
template <class F>
double rate(double seconds, int repeats, F f) {
    std::vector<double> rates;
    for (int k = 0; k < repeats; ++k) {
        const auto t0 = clock_type::now();
        long n = 0;
        while (std::chrono::duration<double>(clock_type::now() - t0).count() < seconds) f(), ++n;
        rates.push_back(static_cast<double>(n) / std::chrono::duration<double>(clock_type::now() - t0).count());
    }
    return median(rates);
}

void gabor_figures(double seconds, int repeats, std::vector<sensing_figure>& out) {
    // a vertical bar sweeping a 160x160 colour frame, as the nose camera delivers it
    std::vector<cv::Mat> frames;
    for (int k = 0; k < 32; ++k) {
        cv::Mat f(160, 160, CV_8UC3, cv::Scalar(60, 60, 60));
        cv::rectangle(f, cv::Point(20 + 3 * k, 30), cv::Point(28 + 3 * k, 130), cv::Scalar(230, 230, 230), cv::FILLED);
        frames.push_back(f);
    }
    double fps[2];
    for (int path = 0; path < 2; ++path) {
        sense::gabor_spec spec;
        spec.path = path == 0 ? sense::gabor_filter_path::separable : sense::gabor_filter_path::opencv_direct;
        sense::gabor_bank bank(spec);
        std::size_t k = 0;
        fps[path] = rate(seconds, repeats, [&] { bank.process(frames[k++ % frames.size()]); });
    }
    out.push_back({"gabor 4 orientations 160x160", "frames/s", fps[0], fps[1], "filter2D direct"});
}

void dvs_figures(double seconds, int repeats, std::vector<sensing_figure>& out) {
    const auto frames = sensing_reference::dvs_frames(true);
    std::vector<sense::dvs_event> events;
    events.reserve(1 << 16);
    sense::dvs_emulator dvs{sense::dvs_spec{}};
    sensing_reference::bare_dvs bare(frames[0]);
    std::size_t k = 0, n_ours = 0, n_bare = 0;
    core::tick t = 0;
    const double ours = rate(seconds, repeats, [&] {
        events.clear();
        n_ours += dvs.process(frames[k++ % frames.size()], t += 1000, events);
    });
    const double frames_ours = static_cast<double>(k);
    k = 0;
    const double reference = rate(seconds, repeats, [&] {
        events.clear();
        bare.process(frames[k % frames.size()], static_cast<std::int64_t>(k + 1) * 1000, events);
        ++k;
        n_bare += events.size();
    });
    out.push_back({"dvs 128x128", "frames/s", ours, reference, "bare per-pixel loop"});
    const double per_frame_ours = static_cast<double>(n_ours) / frames_ours, per_frame_bare = static_cast<double>(n_bare) / static_cast<double>(k);
    out.push_back({"dvs 128x128", "events/s", ours * per_frame_ours, reference * per_frame_bare, "bare per-pixel loop"});
}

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
    gabor_figures(seconds / 2, repeats, out);
    dvs_figures(seconds / 2, repeats, out);
    return out;
}

}  // namespace neuroloop::app
