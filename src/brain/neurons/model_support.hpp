#pragma once
// Pieces the neuron models share: choosing the population's integrator, and advancing the
// receptor conductances of one neuron.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "neuroloop/brain/neuron_model.hpp"
#include "neuroloop/core/suggest.hpp"

namespace neuroloop::brain {

/// The integrator named in the population's `integrator:` key, `fallback` when absent; throws
/// input_error at the key for a name the model does not offer.
template <class Method>
Method pick_integrator(const population_spec& spec, std::initializer_list<std::pair<const char*, Method>> offered, Method fallback) {
    if (spec.integrator.empty()) return fallback;
    std::vector<std::string> names;
    for (const auto& [name, method] : offered) {
        if (spec.integrator == name) return method;
        names.emplace_back(name);
    }
    throw core::input_error(spec.integrator_loc,
                            fmt::format("unknown integrator '{}' for {}{}", spec.integrator, spec.model, core::did_you_mean(spec.integrator, names)),
                            core::one_of(names));
}

/// Decays the receptor conductances of neuron i by one step, adds the arriving increments
/// (zeroing them) and returns Σ g_r and Σ g_r·E_r.
inline std::pair<double, double> step_conductances(const receptor_table& r, double* g, double* in, std::size_t i) {
    const std::size_t nr = r.size();
    double g_sum = 0, ge_sum = 0;
    for (std::size_t k = 0; k < nr; ++k) {
        const double gk = g[i * nr + k] * r.decay[k] + in[i * nr + k];
        in[i * nr + k] = 0;
        g[i * nr + k] = gk;
        g_sum += gk;
        ge_sum += gk * r.e_rev_mV[k];
    }
    return {g_sum, ge_sum};
}

}  // namespace neuroloop::brain
