// pulse_probability (robot→neuron): sets the probability of a probability_pulses stimulus from a
// signal, p = clamp(offset + gain · signal, 0, 1) — or, with signal_prefix, each neuron's own from
// a vector of signals <prefix><first + i> (seed 000's spike-probability vector from the Gabor bank).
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
        stimulus_ = stimulus_setting(a, r, "probability_pulses", [](const brain::stimulus& st) { return st.probabilistic; });
        const std::string prefix = r.text("signal_prefix", "");
        if (prefix.empty()) {
            signal_ = signal_setting(a, r);
        } else {
            const auto first = static_cast<std::size_t>(r.number("first", 0, 0, 1e9));
            const std::size_t n = a.brain.stimuli[stimulus_].count;
            for (std::size_t i = 0; i < n; ++i) {
                const std::string signal = fmt::format("{}{}", prefix, first + i);
                if (!a.signals.find(signal))
                    throw core::input_error(r.loc("signal_prefix"), fmt::format("{}: no signal '{}' for neuron {} of {}", a.spec.name, signal, i, n),
                                            fmt::format("signals {}{} … {}{}, one per neuron of the stimulus", prefix, first, prefix, first + n - 1));
                vector_.push_back(a.signals.declare_input(signal, a.who, 0, r.loc("signal_prefix")));
            }
        }
        gain_ = r.number("gain", 1, -1e9, 1e9);
        offset_ = r.number("offset", 0, -1e9, 1e9);
        r.finish();
    }
    void run(tf_context& c) override {
        auto& prob = c.state.stimulus_probability[stimulus_];
        if (!vector_.empty()) {
            for (std::size_t i = 0; i < vector_.size(); ++i) prob[i] = std::clamp(offset_ + gain_ * c.signals.read(vector_[i]), 0.0, 1.0);
            return;
        }
        const double p = std::clamp(offset_ + gain_ * c.signals.read(signal_), 0.0, 1.0);
        std::fill(prob.begin(), prob.end(), p);
    }

private:
    std::size_t stimulus_, signal_ = 0;
    std::vector<std::size_t> vector_;
    double gain_, offset_;
};

}  // namespace

std::unique_ptr<transfer_function> make_pulse_probability(const tf_args& a) { return std::make_unique<pulse_probability>(a); }

}  // namespace neuroloop::loop
