// expression (either way): a signal computed from others by a muparser expression whose
// variables are signal names, e.g. the eye version command of seed 001's pursuit,
//   world.snake.eye_version.angle + 0.02 * (brain.left.v - brain.right.v)
#include "settings_lookup.hpp"
#include "neuroloop/core/signal_expression.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class expression final : public transfer_function {
public:
    explicit expression(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        expression_.emplace(r.text("expression"), r.loc("expression"), a.spec.name, a.signals, a.who);
        out_ = output_setting(a, r, "");
        r.finish();
    }
    void run(tf_context& c) override { c.signals.write(out_, expression_->evaluate(c.signals)); }

private:
    std::optional<core::signal_expression> expression_;
    std::size_t out_;
};

}  // namespace

std::unique_ptr<transfer_function> make_expression(const tf_args& a) { return std::make_unique<expression>(a); }

}  // namespace neuroloop::loop
