// goal (an observer): watches a signal that should fall — a distance to a target — or, with
// `toward: above`, rise — a height climbed — and reports into summary.json its minimum (or
// maximum), its last value and when it first reached `within` (reached_s, −1 if never), from
// from_s on.
#include <algorithm>
#include <limits>

#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class goal final : public transfer_function {
public:
    explicit goal(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        signal_ = signal_setting(a, r);
        within_ = r.number("within", -1e300, 1e300);
        const std::string toward = r.text("toward", "below");
        if (toward != "below" && toward != "above")
            throw core::input_error(r.loc("toward"), fmt::format("{}: toward '{}'", a.spec.name, toward), "below (a signal that should fall) or above");
        sign_ = toward == "below" ? 1 : -1;
        from_ = static_cast<core::tick>(std::llround(core::ticks_per_s * r.number("from_s", 0, 0, 1e9)));
        r.finish();
    }
    void run(tf_context& c) override {
        if (c.now < from_) return;
        // a rising signal is watched as its negative, so one comparison serves both
        last_ = sign_ * c.signals.read(signal_);
        min_ = std::min(min_, last_);
        if (reached_s_ < 0 && last_ <= sign_ * within_) reached_s_ = core::to_s(c.now);
    }
    std::vector<metric> metrics() const override {
        if (min_ == std::numeric_limits<double>::infinity()) return {};
        return {{sign_ > 0 ? "min" : "max", sign_ * min_}, {"final", sign_ * last_}, {"reached_s", reached_s_}};
    }

private:
    std::size_t signal_;
    double within_, sign_, min_ = std::numeric_limits<double>::infinity(), last_ = 0, reached_s_ = -1;
    core::tick from_;
};

}  // namespace

std::unique_ptr<transfer_function> make_goal(const tf_args& a) { return std::make_unique<goal>(a); }

}  // namespace neuroloop::loop
