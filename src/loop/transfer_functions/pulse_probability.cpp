// pulse_probability (robot→neuron): sets the probability of a probability_pulses stimulus from a
// signal, p = clamp(offset + gain · signal, 0, 1).
#include <algorithm>

#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/suggest.hpp"
#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class pulse_probability final : public transfer_function {
public:
    explicit pulse_probability(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        const std::string name = r.text("stimulus");
        const int k = a.brain.find_stimulus(name);
        std::vector<std::string> names;
        for (const auto& st : a.brain.stimuli)
            if (st.probabilistic) names.push_back(st.name);
        if (k < 0 || !a.brain.stimuli[static_cast<std::size_t>(k)].probabilistic)
            throw core::input_error(r.loc("stimulus"),
                                    fmt::format("{}: no probability_pulses stimulus named '{}'{}", a.spec.name, name, core::did_you_mean(name, names)),
                                    names.empty() ? "a stimulus of kind probability_pulses" : "one of " + core::one_of(names));
        stimulus_ = static_cast<std::size_t>(k);
        signal_ = signal_setting(a, r);
        gain_ = r.number("gain", 1, -1e9, 1e9);
        offset_ = r.number("offset", 0, -1e9, 1e9);
        r.finish();
    }
    void run(tf_context& c) override {
        const double p = std::clamp(offset_ + gain_ * c.signals.read(signal_), 0.0, 1.0);
        auto& prob = c.state.stimulus_probability[stimulus_];
        std::fill(prob.begin(), prob.end(), p);
    }

private:
    std::size_t stimulus_, signal_;
    double gain_, offset_;
};

}  // namespace

std::unique_ptr<transfer_function> make_pulse_probability(const tf_args& a) { return std::make_unique<pulse_probability>(a); }

}  // namespace neuroloop::loop
