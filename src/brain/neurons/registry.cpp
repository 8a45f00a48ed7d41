// The one list of neuron models known by name in brain files.
#include <utility>

#include <fmt/format.h>

#include "neuron_models.hpp"
#include "neuroloop/core/suggest.hpp"

namespace neuroloop::brain {

namespace {
const std::vector<std::pair<std::string, neuron_factory>>& registry() {
    static const std::vector<std::pair<std::string, neuron_factory>> models{
        {"lif_cond", make_lif_cond},
        {"poisson", make_poisson},
    };
    return models;
}
}  // namespace

std::vector<std::string> neuron_model_names() {
    std::vector<std::string> names;
    for (const auto& [name, factory] : registry()) names.push_back(name);
    return names;
}

std::unique_ptr<neuron_model> make_neuron_model(const model_args& args) {
    for (const auto& [name, factory] : registry())
        if (name == args.spec.model) return factory(args);
    throw core::input_error(args.spec.model_loc,
                            fmt::format("unknown neuron model '{}'{}", args.spec.model,
                                        core::did_you_mean(args.spec.model, neuron_model_names())),
                            core::one_of(neuron_model_names()));
}

}  // namespace neuroloop::brain
