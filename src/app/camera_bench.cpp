// `neuroloop bench`'s camera rows: a scene's own cameras, all of them at their own rates and
// sizes, driven through the camera rig as the loop drives them, beside the bare OpenGL work of
// the same frames. The world stands still, so both draw identical scenes and the ratio is the
// cost of the rig's path on the renderer's thread (conversion, switching contexts); the
// hand-over to that thread, which a trial overlaps with physics, is timed apart.
#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "neuroloop/core/signal_bus.hpp"
#include "sensing_bench.hpp"
#include "neuroloop/scenario/scenario.hpp"
#include "loop/trial_parts.hpp"
#include "median.hpp"

namespace neuroloop::app {

namespace {

using clock_type = std::chrono::steady_clock;

camera_figure measure_scene(const std::string& file, double simulated_s, int repeats) {
    // the trial's own cameras, the default observer among them where the scene has none to film
    const auto spec = scenario::read_scenario(file);
    loop::trial_state state(loop::build_trial(spec, {}), 1);
    const world::world& w = state.world();
    loop::camera_rig& rig = *state.engine().rig;
    camera_figure f;
    f.scene = file;
    for (std::size_t i = 0; i < rig.size(); ++i) {
        const auto& c = rig.spec(i);
        f.cameras += fmt::format("{}{} {}x{}@{:g}Hz", i ? ", " : "", c.name, c.width, c.height, c.rate_hz);
    }
    const auto steps = static_cast<core::tick>(simulated_s * core::ticks_per_s) / spec.step;
    // the frames the rig renders in one pass, in its order, for the bare reference
    std::vector<render::camera_view> views;
    // the scene's sensors read the frames as in a trial, on the renderer's thread, so time moves
    // on from pass to pass (a DVS refuses a frame older than its last); their reading is not the
    // cameras' cost and is taken out of the hand-over time
    core::tick t = 0;
    const auto pass = [&](bool record) {
        for (core::tick k = 0; k < steps; ++k, t += spec.step) {
            // as the loop does it, less the physics that would run between begin and finish
            rig.take(t, w);
            rig.begin_render();
            rig.finish_all();
            if (record)
                for (std::size_t i = 0; i < rig.size(); ++i)
                    if (rig.fresh(i) && !rig.live(i)) views.push_back(rig.view(i));
        }
    };
    rig.warm_up(w);
    pass(true);
    f.frames = views.size();
    std::vector<world::visual> visuals;
    w.visuals(visuals);
    render::renderer bare;
    std::vector<double> path, handed, reference;
    for (int r = 0; r < repeats; ++r) {
        const double drawn = rig.render_seconds(), read = rig.reading_seconds();
        const auto t0 = clock_type::now();
        pass(false);
        handed.push_back(std::chrono::duration<double>(clock_type::now() - t0).count() - (rig.reading_seconds() - read));
        path.push_back(rig.render_seconds() - drawn);
        reference.push_back(bare.bare_seconds(visuals, views));
    }
    f.path_s = median(path), f.handed_s = median(handed), f.bare_s = median(reference);
    return f;
}

}  // namespace

std::vector<camera_figure> measure_cameras(const std::vector<std::string>& scenes, double simulated_s, int repeats) {
    std::vector<camera_figure> out;
    for (const auto& s : scenes) out.push_back(measure_scene(s, simulated_s, repeats));
    return out;
}

}  // namespace neuroloop::app
