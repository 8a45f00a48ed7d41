#pragma once
// A muparser expression whose variables are signal names (and, optionally, a few local values
// such as the time in a stage): parsed once, each evaluation reads the signals and runs bytecode.
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include <muParser.h>

#include "neuroloop/core/settings.hpp"
#include "neuroloop/core/signal_bus.hpp"

namespace neuroloop::loop {

class signal_expression {
public:
    /// `locals` are names the expression may use besides signals, with where their values live;
    /// the signals it names are declared as read by `reader`. Throws input_error at `loc` (owner
    /// names the component) for bad syntax or unknown names.
    signal_expression(const std::string& text, const core::source_loc& loc, const std::string& owner, core::signal_bus& signals,
                      core::signal_bus::component reader, std::vector<std::pair<std::string, const double*>> locals = {});
    signal_expression(const signal_expression&) = delete;  // muparser keeps pointers into *this
    signal_expression& operator=(const signal_expression&) = delete;

    double evaluate(const core::signal_bus& signals);

private:
    static double* variable(const char* name, void* self);
    mu::Parser parser_;
    std::vector<std::string> names_;
    std::deque<double> values_;  // a deque keeps earlier addresses valid
    std::vector<std::size_t> signals_;
    std::vector<std::pair<std::size_t, const double*>> locals_;  // value slot ← local
};

}  // namespace neuroloop::loop
