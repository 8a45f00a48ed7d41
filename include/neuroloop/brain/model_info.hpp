#pragma once
// What a neuron model takes and holds, for `neuroloop info MODEL`. It is found by building the
// model with no parameters and noting each one it asks for, with its default and range, so the
// list is the code's own and cannot drift from it.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace neuroloop::brain {

struct parameter_info {
    std::string name;  ///< as written under `params:`; its unit is the suffix (C_pF: pF)
    double fallback = 0, lo = -1e300, hi = 1e300;
};

struct neuron_model_info {
    std::vector<parameter_info> parameters;
    std::vector<std::pair<std::string, double>> state;  ///< each state variable and its value before `init:`
    std::vector<std::string> integrators;               ///< offered under `integrator:`, if any
    std::string default_integrator;
    /// Non-empty when the model needs more than parameters to be built (an ensemble, compartments):
    /// what it said, as the lists above may then be partial.
    std::string needs;
};

/// The description of the neuron model called `name`; nullopt if there is none.
std::optional<neuron_model_info> describe_neuron_model(const std::string& name);

/// The unit a parameter's name ends in (`tau_w_ms` → "ms"), or "" (a plain number).
std::string unit_of(const std::string& parameter);

}  // namespace neuroloop::brain
