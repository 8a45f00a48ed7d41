#pragma once
// A muparser expression whose variables are signal names (and, optionally, a few local values
// such as the time in a stage): parsed once, each evaluation reads the published signals and
// runs bytecode. In core so that any module that reads the signal bus (transfer functions, the
// world's actor) can evaluate one without knowing of the others.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "neuroloop/core/error.hpp"
#include "neuroloop/core/signal_bus.hpp"

namespace neuroloop::core {

class signal_expression {
public:
    /// `locals` are names the expression may use besides signals, with where their values live;
    /// the signals it names are declared as read by `reader`. Throws input_error at `loc` (owner
    /// names the component) for bad syntax or unknown names, suggesting the closest signal.
    signal_expression(const std::string& text, const source_loc& loc, const std::string& owner, signal_bus& signals, signal_bus::component reader,
                      std::vector<std::pair<std::string, const double*>> locals = {});
    ~signal_expression();
    signal_expression(const signal_expression&) = delete;  // muparser keeps pointers into its state
    signal_expression& operator=(const signal_expression&) = delete;

    /// The value over the signals as last published; allocates nothing.
    double evaluate(const signal_bus& signals);

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace neuroloop::core
