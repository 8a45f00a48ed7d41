#pragma once
// Builds and steps a brain from brain-file YAML, as the engine does.
#include <vector>

#include "../test_util.hpp"
#include "neuroloop/brain/brain.hpp"
#include "neuroloop/scenario/scenario.hpp"

namespace neuroloop::test {

struct brain_run {
    brain::brain_model model;
    core::thread_team team;
    brain::brain_state state;
    std::vector<brain::spike> spikes;

    brain_run(const std::string& yaml, std::size_t threads = 1, std::uint64_t seed = 1)
        : model(build(yaml, seed)), team(threads), state(model, threads, 1) {}
    explicit brain_run(const brain::brain_spec& spec, std::size_t threads = 1, std::uint64_t seed = 1)
        : model(brain::build_brain(spec, seed)), team(threads), state(model, threads, 1) {}

    static brain::brain_model build(const std::string& yaml, std::uint64_t seed) {
        temp_dir d;
        return brain::build_brain(scenario::read_brain_file(d.file("brain.yaml", yaml)), seed);
    }

    /// Advances one brain step at a time, collecting spikes.
    void steps(std::uint64_t n) {
        for (std::uint64_t k = 0; k < n; ++k) {
            const auto first = state.step;
            brain::advance(model, state, team, 1);
            brain::for_each_spike(state, first, 1, [&](const brain::spike& s) { spikes.push_back(s); });
        }
    }
    double var(const std::string& pop, const std::string& v, std::size_t i) {
        return (*brain::find_column(model, state, static_cast<std::size_t>(model.find_population(pop)), v))[i];
    }
};

/// A brain of brains/reference/, to be adjusted by the test before it is built.
inline brain::brain_spec reference_brain(const std::string& name) {
    return scenario::read_brain_file(source("brains/reference/" + name + ".yaml"));
}

}  // namespace neuroloop::test
