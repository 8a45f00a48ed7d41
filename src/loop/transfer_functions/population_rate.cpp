// population_rate (neuron→robot): the mean rate of a population over the last period, published
// as a signal (default brain.<population>.rate_hz), e.g. to drive a motor.
#include <algorithm>

#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/core/suggest.hpp"
#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class population_rate final : public transfer_function {
public:
    explicit population_rate(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        pop_ = population_setting(a, r);
        const auto& pop = a.brain.populations[pop_];
        out_ = output_setting(a, r, fmt::format("brain.{}.rate_hz", pop.name));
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

}  // namespace

std::unique_ptr<transfer_function> make_population_rate(const tf_args& a) { return std::make_unique<population_rate>(a); }

}  // namespace neuroloop::loop
