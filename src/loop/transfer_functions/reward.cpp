// reward (robot→neuron): a reward gain · signal for reward-modulated STDP, applied whenever it is
// not zero (seed 000's reward by voice or touch).
#include <algorithm>

#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/suggest.hpp"
#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class reward final : public transfer_function {
public:
    explicit reward(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        if (!a.brain.stdp.any_reward_modulated())
            throw core::input_error(a.spec.loc, fmt::format("{}: the brain has no reward-modulated STDP", a.spec.name),
                                    "a projection with stdp: {reward_modulated: true}");
        signal_ = signal_setting(a, r);
        gain_ = r.number("gain", 1, -1e9, 1e9);
        r.finish();
    }
    void run(tf_context& c) override { brain::apply_reward(c.brain, c.state, gain_ * c.signals.read(signal_)); }

private:
    std::size_t signal_;
    double gain_;
};

}  // namespace

std::unique_ptr<transfer_function> make_reward(const tf_args& a) { return std::make_unique<reward>(a); }

}  // namespace neuroloop::loop
