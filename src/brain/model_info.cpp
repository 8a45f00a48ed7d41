#include "neuroloop/brain/model_info.hpp"

#include <algorithm>
#include <array>

#include "neuroloop/brain/neuron_model.hpp"
#include "neuroloop/core/error.hpp"
#include "param_reader.hpp"

namespace neuroloop::brain {

std::optional<neuron_model_info> describe_neuron_model(const std::string& name) {
    const auto names = neuron_model_names();
    if (std::find(names.begin(), names.end(), name) == names.end()) return std::nullopt;
    population_spec spec;
    spec.name = "described", spec.size = 1, spec.model = name;
    const receptor_table receptors;
    neuron_model_info info;
    describing = &info;
    try {
        const auto model = make_neuron_model({spec, 0.1, receptors, 0});
        const auto values = model->default_state();
        const auto& state = model->state_names();
        for (std::size_t i = 0; i < state.size(); ++i) info.state.emplace_back(state[i], i < values.size() ? values[i] : 0.0);
    } catch (const core::input_error& e) {
        // the message without the place, which is no file here
        std::string what = e.what();
        for (const std::string where : {"<input>: ", "population 'described': "})
            if (const auto at = what.find(where); at != std::string::npos) what = what.substr(at + where.size());
        info.needs = what;
    }
    describing = nullptr;
    return info;
}

std::string unit_of(const std::string& parameter) {
    static constexpr std::array units{"ms", "s", "mV", "V", "pF", "uF_cm2", "nS", "uS", "mS_cm2", "pA", "nA", "Hz", "hz", "um", "um2", "uM", "mM"};
    for (const char* u : units) {
        const std::string suffix = std::string("_") + u;
        if (parameter.size() > suffix.size() && parameter.compare(parameter.size() - suffix.size(), suffix.size(), suffix) == 0) return u;
    }
    return "";
}

}  // namespace neuroloop::brain
