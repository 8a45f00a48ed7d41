#include "signal_expression.hpp"

#include <fmt/format.h>

#include "neuroloop/core/suggest.hpp"

namespace neuroloop::loop {

signal_expression::signal_expression(const std::string& text, const core::source_loc& loc, const std::string& owner, core::signal_bus& signals,
                                     core::signal_bus::component reader, std::vector<std::pair<std::string, const double*>> locals) {
    try {
        parser_.DefineNameChars("0123456789_.abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ");
        parser_.SetVarFactory(&signal_expression::variable, this);
        parser_.SetExpr(text);
        parser_.Eval();  // parses, creating every variable it names
    } catch (const mu::Parser::exception_type& e) {
        throw core::input_error(loc, fmt::format("{}: {} in '{}'", owner, e.GetMsg(), text), "an expression of signal names in muparser syntax");
    }
    for (std::size_t k = 0; k < names_.size(); ++k) {
        bool local = false;
        for (const auto& [name, value] : locals)
            if (names_[k] == name) locals_.emplace_back(k, value), local = true;
        if (local) continue;
        if (!signals.find(names_[k]))
            throw core::input_error(loc, fmt::format("{}: no signal named '{}'{}", owner, names_[k], core::did_you_mean(names_[k], signals.names())),
                                    "signals published by the world, the sensors or earlier transfer functions");
        signals_.push_back(signals.declare_input(names_[k], reader, 0, loc));
    }
}

double signal_expression::evaluate(const core::signal_bus& signals) {
    std::size_t s = 0;
    for (std::size_t k = 0; k < values_.size(); ++k) {
        bool local = false;
        for (const auto& [slot, value] : locals_)
            if (slot == k) values_[k] = *value, local = true;
        if (!local) values_[k] = signals.read(signals_[s++]);
    }
    return parser_.Eval();
}

double* signal_expression::variable(const char* name, void* self) {
    auto* e = static_cast<signal_expression*>(self);
    e->names_.emplace_back(name);
    return &e->values_.emplace_back(0.0);
}

}  // namespace neuroloop::loop
