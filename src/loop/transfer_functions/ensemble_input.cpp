// ensemble_input (robot→neuron): one dimension of an ensemble's value input from a signal,
// x_d = offset + gain · signal (seed 001's event ratios α_L, α_R into the input ensembles).
#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/suggest.hpp"
#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class ensemble_input final : public transfer_function {
public:
    explicit ensemble_input(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        stimulus_ = stimulus_setting(a, r, "value", [](const brain::stimulus& st) { return !st.initial_value.empty(); });
        const double dims = static_cast<double>(a.brain.stimuli[stimulus_].initial_value.size());
        dimension_ = static_cast<std::size_t>(r.number("dimension", 0, 0, dims - 1));
        signal_ = signal_setting(a, r);
        gain_ = r.number("gain", 1, -1e9, 1e9);
        offset_ = r.number("offset", 0, -1e9, 1e9);
        r.finish();
    }
    void run(tf_context& c) override { c.state.stimulus_value[stimulus_][dimension_] = offset_ + gain_ * c.signals.read(signal_); }

private:
    std::size_t stimulus_, dimension_, signal_;
    double gain_, offset_;
};

}  // namespace

std::unique_ptr<transfer_function> make_ensemble_input(const tf_args& a) { return std::make_unique<ensemble_input>(a); }

}  // namespace neuroloop::loop
