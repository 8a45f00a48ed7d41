#include "neuroloop/core/signal_expression.hpp"

#include <deque>

#include <fmt/format.h>
#include <muParser.h>

#include "neuroloop/core/suggest.hpp"

namespace neuroloop::core {

struct signal_expression::impl {
    mu::Parser parser;
    std::vector<std::string> names;
    std::deque<double> values;  // a deque keeps earlier addresses valid
    std::vector<std::size_t> signals;
    std::vector<std::pair<std::size_t, const double*>> locals;  // value slot ← local

    static double* variable(const char* name, void* self) {
        auto* e = static_cast<impl*>(self);
        e->names.emplace_back(name);
        return &e->values.emplace_back(0.0);
    }
};

signal_expression::signal_expression(const std::string& text, const source_loc& loc, const std::string& owner, signal_bus& signals,
                                     signal_bus::component reader, std::vector<std::pair<std::string, const double*>> locals)
    : impl_(std::make_unique<impl>()) {
    auto& e = *impl_;
    try {
        e.parser.DefineNameChars("0123456789_.abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ");
        e.parser.SetVarFactory(&impl::variable, &e);
        e.parser.SetExpr(text);
        e.parser.Eval();  // parses, creating every variable it names
    } catch (const mu::Parser::exception_type& x) {
        throw input_error(loc, fmt::format("{}: {} in '{}'", owner, x.GetMsg(), text), "an expression of signal names in muparser syntax");
    }
    for (std::size_t k = 0; k < e.names.size(); ++k) {
        bool local = false;
        for (const auto& [name, value] : locals)
            if (e.names[k] == name) e.locals.emplace_back(k, value), local = true;
        if (local) continue;
        if (!signals.find(e.names[k]))
            throw input_error(loc, fmt::format("{}: no signal named '{}'{}", owner, e.names[k], did_you_mean(e.names[k], signals.names())),
                              "signals published by the world, the sensors or earlier transfer functions");
        e.signals.push_back(signals.declare_input(e.names[k], reader, 0, loc));
    }
}

signal_expression::~signal_expression() = default;

double signal_expression::evaluate(const signal_bus& signals) {
    auto& e = *impl_;
    std::size_t s = 0;
    for (std::size_t k = 0; k < e.values.size(); ++k) {
        bool local = false;
        for (const auto& [slot, value] : e.locals)
            if (slot == k) e.values[k] = *value, local = true;
        if (!local) e.values[k] = signals.read(e.signals[s++]);
    }
    return e.parser.Eval();
}

}  // namespace neuroloop::core
