// The built-in transfer functions, registered by type:
//   population_rate  neuron→robot: mean rate of a population over the last period, published as
//                    a signal (default brain.<population>.rate_hz), e.g. to drive a motor
//   poisson_rate     robot→neuron: sets the rate of a Poisson population from a signal,
//                    rate = max(0, offset_hz + gain_hz · signal)
//   state_readout    neuron→robot: a state variable (default v) of one neuron, or its mean over
//                    the population, as a signal offset + gain · value (e.g. leaky-integrator
//                    motor neurons to a joint command)
//   reward           robot→neuron: a reward gain · signal for reward-modulated STDP, applied
//                    whenever it is not zero (seed 000's reward by voice or touch)
//   pulse_probability  robot→neuron: sets the probability of a probability_pulses stimulus
//                    from a signal, p = clamp(offset + gain · signal, 0, 1)
#include <algorithm>
#include <functional>

#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/registry.hpp"
#include "neuroloop/core/suggest.hpp"
#include "neuroloop/loop/transfer_function.hpp"

namespace neuroloop::loop {

namespace {

std::size_t population_setting(const tf_args& a, core::settings_reader& r) {
    const std::string name = r.text("population");
    const int p = a.brain.find_population(name);
    if (p < 0) {
        std::vector<std::string> names;
        for (const auto& pop : a.brain.populations) names.push_back(pop.name);
        throw core::input_error(r.loc("population"),
                                fmt::format("{}: no population named '{}'{}", a.spec.name, name, core::did_you_mean(name, names)),
                                "one of " + core::one_of(names));
    }
    return static_cast<std::size_t>(p);
}

std::size_t signal_setting(const tf_args& a, core::settings_reader& r) {
    const std::string signal = r.text("signal");
    const auto s = a.signals.find(signal);
    if (!s)
        throw core::input_error(r.loc("signal"),
                                fmt::format("{}: no signal named '{}'{}", a.spec.name, signal, core::did_you_mean(signal, a.signals.names())),
                                a.signals.names().empty() ? "a signal published by the world or another transfer function"
                                                          : "one of " + core::one_of(a.signals.names()));
    return *s;
}

class population_rate final : public transfer_function {
public:
    explicit population_rate(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        pop_ = population_setting(a, r);
        const auto& pop = a.brain.populations[pop_];
        out_ = a.signals.declare(r.text("output", fmt::format("brain.{}.rate_hz", pop.name)));
        r.finish();
        scale_ = 1.0 / (static_cast<double>(pop.size) * core::to_s(a.period));
    }
    void run(tf_context& c) override {
        const std::uint64_t n = c.spike_counts[pop_];
        c.signals.write(out_, static_cast<double>(n - last_) * scale_);
        last_ = n;
    }

private:
    std::size_t pop_, out_;
    double scale_;
    std::uint64_t last_ = 0;
};

class poisson_rate final : public transfer_function {
public:
    explicit poisson_rate(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        pop_ = population_setting(a, r);
        if (!a.brain.populations[pop_].model->is_source())
            throw core::input_error(r.loc("population"), fmt::format("{}: population '{}' is not a Poisson source", a.spec.name,
                                                                     a.brain.populations[pop_].name),
                                    "a population of model 'poisson'");
        signal_ = signal_setting(a, r);
        gain_ = r.number("gain_hz", 1, -1e9, 1e9);
        offset_ = r.number("offset_hz", 0, -1e9, 1e9);
        r.finish();
    }
    void run(tf_context& c) override {
        const double rate = std::max(0.0, offset_ + gain_ * c.signals.read(signal_));
        auto* col = brain::find_column(c.brain, c.state, pop_, "rate_hz");
        std::fill(col->begin(), col->end(), rate);
    }

private:
    std::size_t pop_, signal_;
    double gain_, offset_;
};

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

class state_readout final : public transfer_function {
public:
    explicit state_readout(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        pop_ = population_setting(a, r);
        const auto& pop = a.brain.populations[pop_];
        variable_ = r.text("variable", "v");
        const auto& vars = pop.model->state_names();
        const auto it = std::find(vars.begin(), vars.end(), variable_);
        if (it == vars.end())
            throw core::input_error(r.loc("variable"),
                                    fmt::format("{}: '{}' has no state variable '{}'{}", a.spec.name, pop.name, variable_, core::did_you_mean(variable_, vars)),
                                    "one of " + core::one_of(vars));
        const double neuron = r.number("neuron", -1, -1, static_cast<double>(pop.size) - 1);
        neuron_ = neuron < 0 ? -1 : static_cast<std::int64_t>(neuron);
        gain_ = r.number("gain", 1, -1e9, 1e9);
        offset_ = r.number("offset", 0, -1e9, 1e9);
        out_ = a.signals.declare(r.text("output", fmt::format("brain.{}.{}", pop.name, variable_)));
        r.finish();
    }
    void run(tf_context& c) override {
        const auto& col = *brain::find_column(c.brain, c.state, pop_, variable_);
        double value = 0;
        if (neuron_ >= 0) {
            value = col[static_cast<std::size_t>(neuron_)];
        } else {
            for (double x : col) value += x;
            value /= static_cast<double>(col.size());
        }
        c.signals.write(out_, offset_ + gain_ * value);
    }

private:
    std::size_t pop_, out_;
    std::string variable_;
    std::int64_t neuron_;
    double gain_, offset_;
};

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

using factory = std::function<std::unique_ptr<transfer_function>(const tf_args&)>;

const core::registry<factory>& types() {
    static const core::registry<factory> list{
        {"population_rate", [](const tf_args& a) { return std::make_unique<population_rate>(a); }},
        {"poisson_rate", [](const tf_args& a) { return std::make_unique<poisson_rate>(a); }},
        {"pulse_probability", [](const tf_args& a) { return std::make_unique<pulse_probability>(a); }},
        {"reward", [](const tf_args& a) { return std::make_unique<reward>(a); }},
        {"state_readout", [](const tf_args& a) { return std::make_unique<state_readout>(a); }},
    };
    return list;
}

}  // namespace

std::vector<std::string> transfer_function_types() { return types().names(); }

std::unique_ptr<transfer_function> make_transfer_function(const tf_args& a) {
    if (const auto* make = types().find(a.spec.type)) return (*make)(a);
    throw core::input_error(a.spec.type_loc,
                            fmt::format("unknown transfer function type '{}'{}", a.spec.type, core::did_you_mean(a.spec.type, transfer_function_types())),
                            core::one_of(transfer_function_types()));
}

}  // namespace neuroloop::loop
