#pragma once
// The message of the input_error that loading a scenario (and building it, as `check` does) throws.
#include <string>

#include "../test_util.hpp"
#include "neuroloop/loop/trial.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::test {

inline std::string error_of(const temp_dir& d, const std::string& scene) {
    try {
        const auto spec = scenario::read_scenario(d.file("scene.yaml", scene));
        loop::trial t(spec, {});
    } catch (const core::input_error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace neuroloop::test
