// The one list of transfer functions known by type in scenario files.
#include <functional>

#include <fmt/format.h>

#include "neuroloop/core/registry.hpp"
#include "neuroloop/core/suggest.hpp"
#include "transfer_functions.hpp"

namespace neuroloop::loop {

namespace {

using factory = std::function<std::unique_ptr<transfer_function>(const tf_args&)>;

const core::registry<factory>& types() {
    static const core::registry<factory> list{
        {"population_rate", make_population_rate},
        {"poisson_rate", make_poisson_rate},
        {"pulse_probability", make_pulse_probability},
        {"reward", make_reward},
        {"state_readout", make_state_readout},
        {"dominance", make_dominance},
        {"ensemble_input", make_ensemble_input},
        {"decoded_readout", make_decoded_readout},
        {"expression", make_expression},
        {"tracking", make_tracking},
        {"goal", make_goal},
        {"stages", make_stages},
    };
    return list;
}

}  // namespace

std::vector<std::string> transfer_function_types() { return types().names(); }

std::unique_ptr<transfer_function> make_transfer_function(const tf_args& a) {
    if (!a.spec.stages.empty() && a.spec.type != "stages")
        throw core::input_error(a.spec.stages_loc, fmt::format("{}: only a stages transfer function has stages, not type {}", a.spec.name, a.spec.type), "type: stages");
    if (const auto* make = types().find(a.spec.type))
        return (*make)({a.spec, a.brain, a.signals, a.period, a.signals.declare_component(fmt::format("transfer function '{}'", a.spec.name), a.spec.loc, a.spec.rate_hz)});
    throw core::input_error(a.spec.type_loc,
                            fmt::format("unknown transfer function type '{}'{}", a.spec.type, core::did_you_mean(a.spec.type, transfer_function_types())),
                            core::one_of(transfer_function_types()));
}

}  // namespace neuroloop::loop
