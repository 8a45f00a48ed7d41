// Spike source that fires at given times: `spike_times_ms` lists, per neuron, its spike times.
// A time t fires in the step that contains it, [n·dt, (n+1)·dt); two times in one step make
// one spike. No parameters.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "../param_reader.hpp"
#include "neuron_models.hpp"

namespace neuroloop::brain {

namespace {

class spike_generator final : public neuron_model {
public:
    explicit spike_generator(const model_args& a) {
        param_reader(a.spec.params, a.spec.loc).finish();
        if (a.spec.spike_times_ms.size() != a.spec.size)
            throw core::input_error(a.spec.spike_times_loc.line ? a.spec.spike_times_loc : a.spec.loc,
                                    fmt::format("spike_generator '{}' has {} neurons but {} lists of spike times", a.spec.name,
                                                a.spec.size, a.spec.spike_times_ms.size()),
                                    "spike_times_ms: one list per neuron");
        for (const auto& times : a.spec.spike_times_ms) {
            std::vector<std::uint64_t> steps;
            for (double t : times) steps.push_back(static_cast<std::uint64_t>(std::floor(t / a.dt_ms + 1e-9)));
            std::sort(steps.begin(), steps.end());
            steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
            steps_.push_back(std::move(steps));
        }
    }
    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {0.0}; }
    bool is_source() const override { return true; }

    void advance(neuron_block& b) const override {
        double* next = b.vars[0];  // index of the neuron's next spike; a double like every column
        std::size_t n = 0;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            const auto& steps = steps_[i];
            auto k = static_cast<std::size_t>(next[i]);
            while (k < steps.size() && steps[k] < b.step) ++k;  // times before a restart from a later state
            if (k < steps.size() && steps[k] == b.step) {
                b.fired[n++] = static_cast<std::uint32_t>(i);
                ++k;
            }
            next[i] = static_cast<double>(k);
        }
        b.n_fired = n;
    }

private:
    inline static const std::vector<std::string> names_{"next_spike"};
    std::vector<std::vector<std::uint64_t>> steps_;
};

}  // namespace

std::unique_ptr<neuron_model> make_spike_generator(const model_args& a) { return std::make_unique<spike_generator>(a); }

}  // namespace neuroloop::brain
