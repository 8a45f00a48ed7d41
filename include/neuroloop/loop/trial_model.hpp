#pragma once
// What a trial is, built once and never changed while it runs (as MuJoCo's mjModel): the scene,
// the brain's network, and the schedule every step follows. trial_state (trial_state.hpp) holds
// everything that changes; step() advances one from the other.
#include <cstdint>
#include <memory>
#include <optional>

#include "neuroloop/brain/brain_model.hpp"
#include "neuroloop/core/ticks.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::loop {

struct sound_library;

struct trial_options {
    std::optional<double> duration_s;    ///< overrides the scenario's
    std::optional<std::uint64_t> seed;   ///< overrides the scenario's
    bool video = true;                   ///< film the trial (when the scene has something to film)
};

struct trial_model {
    scenario::scenario_spec spec;
    std::uint64_t seed = 1;
    core::tick step = 1000;                 ///< loop step Δ
    std::uint64_t n_steps = 0;              ///< the trial's duration in loop steps
    std::uint64_t brain_steps_per_step = 1;
    core::tick trace_period = 1000;         ///< traces.csv rows every this many ticks (a whole number of steps)
    bool video = true;
    brain::brain_model brain;
    /// the clips of the scene's sound files when the trial is filmed (nullptr: none); the
    /// video's sound track is mixed from them
    std::shared_ptr<const sound_library> sounds;

    double duration_ms() const { return static_cast<double>(n_steps) * core::to_ms(step); }
};

/// Builds the brain and the schedule; throws core::input_error with the scene location. The
/// components that hold state (world, transfer functions, cameras, …) are built by trial_state,
/// which validates the rest of the scene.
std::shared_ptr<const trial_model> build_trial(const scenario::scenario_spec& spec, const trial_options& options);

}  // namespace neuroloop::loop
