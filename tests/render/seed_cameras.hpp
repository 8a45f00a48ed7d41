#pragma once
// A seed scene's cameras as placed at the start of its trial, and the visuals they see, for
// tests that draw them in other ways and compare.
#include <string>
#include <vector>

#include "../test_util.hpp"
#include "loop/trial_parts.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::test {

struct seed_cameras {
    explicit seed_cameras(const std::string& scene) : state(loop::build_trial(scenario::read_scenario(source("scenes/" + scene + ".yaml")), {}), 1) {
        loop::camera_rig& rig = *state.engine().rig;
        rig.take(0, state.world());
        state.world().visuals(visuals);
        for (std::size_t i = 0; i < rig.size(); ++i) views.push_back(rig.view(i)), names.push_back(rig.spec(i).name);
    }
    loop::trial_state state;  ///< owns what the visuals point to
    std::vector<world::visual> visuals;
    std::vector<render::camera_view> views;
    std::vector<std::string> names;
};

}  // namespace neuroloop::test
