// Poisson spike source: each step, a neuron fires with probability rate·dt.
//
// | parameter | default | unit |
// |-----------|---------|------|
// | rate_hz   | 10      | Hz   |
//
// State `rate_hz` may be rewritten at run time by a transfer function. Draws come from a
// counter-based stream keyed by (population, neuron, step), so the spikes do not depend on how
// the population is split among threads.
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
        p.finish();
    }
    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {rate_}; }
    bool is_source() const override { return true; }

    void advance(neuron_block& b) const override {
        const double* rate = b.vars[0];
        std::size_t n = 0;
        for (std::size_t i = b.begin; i < b.end; ++i)
            if (core::counter_uniform(key_, i, b.step) < rate[i] * dt_s_) b.fired[n++] = static_cast<std::uint32_t>(i);
        b.n_fired = n;
    }

private:
    inline static const std::vector<std::string> names_{"rate_hz"};
    std::uint64_t key_;
    double dt_s_, rate_;
};

}  // namespace

std::unique_ptr<neuron_model> make_poisson(const model_args& a) { return std::make_unique<poisson>(a); }

}  // namespace neuroloop::brain
