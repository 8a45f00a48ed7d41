// Poisson spike source: each step, a neuron draws an event with probability rate·dt. Two
// options make it a renewal process of another kind, as PyNN's sources are: a dead time after
// each spike (SpikeSourcePoissonRefractory; the event rate is raised to rate / (1 − rate·τ) so
// the mean rate stays `rate_hz`), and a gamma order k, where every k-th event is a spike
// (SpikeSourceGamma with integer shape k: intervals Gamma(k, rate_hz), mean rate rate_hz / k).
//
// | parameter    | default | unit |
// |--------------|---------|------|
// | rate_hz      | 10      | Hz   |
// | dead_time_ms | 0       | ms   |
// | gamma_order  | 1       |      |
//
// State `rate_hz` may be rewritten at run time by a transfer function; with gamma_order > 1,
// `events` counts the events since the last spike. Draws come from a counter-based stream keyed
// by (population, neuron, step), so the spikes do not depend on how the population is split
// among threads.
#include <cmath>

#include "../param_reader.hpp"
#include "neuron_models.hpp"
#include "neuroloop/core/rng.hpp"

namespace neuroloop::brain {

namespace {

class poisson final : public neuron_model {
public:
    explicit poisson(const model_args& a) : key_(a.rng_key), dt_s_(a.dt_ms * 1e-3) {
        param_reader p(a.spec.params, a.spec.loc);
        rate_ = p.get("rate_hz", 10, 0, 1.0 / dt_s_);
        const double dead_ms = p.get("dead_time_ms", 0, 0, 1e6);
        order_ = static_cast<std::uint32_t>(p.get("gamma_order", 1, 1, 1000));
        p.finish();
        dead_steps_ = static_cast<std::int32_t>(std::lround(dead_ms / a.dt_ms));
        dead_s_ = dead_steps_ * dt_s_;
        if (order_ > 1) names_.push_back("events");
    }
    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return order_ > 1 ? std::vector<double>{rate_, 0.0} : std::vector<double>{rate_}; }
    bool is_source() const override { return true; }

    void advance(neuron_block& b) const override {
        const double* rate = b.vars[0];
        double* events = order_ > 1 ? b.vars[1] : nullptr;
        std::size_t n = 0;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            if (b.refractory[i] > 0) {
                --b.refractory[i];
                continue;
            }
            const double r = dead_steps_ > 0 && rate[i] * dead_s_ < 1 ? rate[i] / (1 - rate[i] * dead_s_) : rate[i];
            if (!(core::counter_uniform(key_, i, b.step) < r * dt_s_)) continue;
            if (events && ++events[i] < order_) continue;
            if (events) events[i] = 0;
            b.refractory[i] = dead_steps_;
            b.fired[n++] = static_cast<std::uint32_t>(i);
        }
        b.n_fired = n;
    }

private:
    std::vector<std::string> names_{"rate_hz"};
    std::uint64_t key_;
    double dt_s_, rate_, dead_s_ = 0;
    std::int32_t dead_steps_ = 0;
    std::uint32_t order_ = 1;
};

}  // namespace

std::unique_ptr<neuron_model> make_poisson(const model_args& a) { return std::make_unique<poisson>(a); }

}  // namespace neuroloop::brain
