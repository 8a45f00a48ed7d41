// expression (either way): a signal computed from others by a muparser expression whose
// variables are signal names, e.g. the eye version command of seed 001's pursuit,
//   world.snake.eye_version.angle + 0.02 * (brain.left.v - brain.right.v)
// The expression is parsed once; each run reads the signals it uses and evaluates bytecode.
#include <deque>

#include <fmt/format.h>
#include <muParser.h>

#include "neuroloop/core/suggest.hpp"
#include "settings_lookup.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

class expression final : public transfer_function {
public:
    explicit expression(const tf_args& a) {
        core::settings_reader r(a.spec.settings, a.spec.name);
        const std::string text = r.text("expression");
        try {
            parser_.DefineNameChars("0123456789_.abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ");
            parser_.SetVarFactory(&expression::variable, this);
            parser_.SetExpr(text);
            parser_.Eval();  // parses, creating every variable it names
        } catch (const mu::Parser::exception_type& e) {
            throw core::input_error(r.loc("expression"), fmt::format("{}: {} in '{}'", a.spec.name, e.GetMsg(), text),
                                    "an expression of signal names in muparser syntax");
        }
        for (std::size_t k = 0; k < names_.size(); ++k) {
            const auto s = a.signals.find(names_[k]);
            if (!s)
                throw core::input_error(r.loc("expression"),
                                        fmt::format("{}: no signal named '{}'{}", a.spec.name, names_[k], core::did_you_mean(names_[k], a.signals.names())),
                                        "signals published by the world, the sensors or earlier transfer functions");
            signals_.push_back(*s);
        }
        out_ = a.signals.declare(r.text("output"));
        r.finish();
    }
    void run(tf_context& c) override {
        for (std::size_t k = 0; k < signals_.size(); ++k) values_[k] = c.signals.read(signals_[k]);
        c.signals.write(out_, parser_.Eval());
    }

private:
    static double* variable(const char* name, void* self) {
        auto* e = static_cast<expression*>(self);
        e->names_.emplace_back(name);
        return &e->values_.emplace_back(0.0);  // a deque keeps earlier addresses valid
    }
    mu::Parser parser_;
    std::vector<std::string> names_;
    std::deque<double> values_;
    std::vector<std::size_t> signals_;
    std::size_t out_;
};

}  // namespace

std::unique_ptr<transfer_function> make_expression(const tf_args& a) { return std::make_unique<expression>(a); }

}  // namespace neuroloop::loop
