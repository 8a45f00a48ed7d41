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
#include "../param_reader.hpp"

namespace neuroloop::brain {

/// The integrator named in the population's `integrator:` key, `fallback` when absent; throws
/// input_error at the key for a name the model does not offer.
template <class Method>
Method pick_integrator(const population_spec& spec, std::initializer_list<std::pair<const char*, Method>> offered, Method fallback) {
    std::vector<std::string> names;
    for (const auto& [name, method] : offered) {
        if (!spec.integrator.empty() && spec.integrator == name) return method;
        names.emplace_back(name);
        if (describing && method == fallback) describing->default_integrator = name;
    }
    if (describing) describing->integrators = names;
    if (spec.integrator.empty()) return fallback;
    throw core::input_error(spec.integrator_loc,
                            fmt::format("unknown integrator '{}' for {}{}", spec.integrator, spec.model, core::did_you_mean(spec.integrator, names)),
                            core::one_of(names));
}

/// Advances receptor k of neuron i by one step with its exact propagator, adds the arriving
/// increment (zeroing it) and returns its conductance [nS] or, for a current receptor, current [pA].
inline double step_receptor(const receptor_table& r, double* g, double* g_aux, double* in, std::size_t i, std::size_t k) {
    using shape = receptor_spec::shape;
    const std::size_t j = i * r.size() + k;
    const double arriving = in[j] * r.jump[k];
    in[j] = 0;
    double gk = g[j] * r.decay[k] + arriving;  // exponential
    switch (r.shape[k]) {
        case shape::exponential:
            break;
        case shape::alpha:  // x' = −x/τ, g' = (x − g)/τ: g(t) = x₀ (t/τ) e^{−t/τ}
            gk = (g[j] + g_aux[j] * r.decay_rise[k]) * r.decay[k];
            g_aux[j] = g_aux[j] * r.decay[k] + arriving;
            break;
        case shape::dual_exponential: {  // g = a − b, a with τ, b with τ_rise; g_aux holds b
            const double b = g_aux[j] * r.decay_rise[k] + arriving;
            gk = (g[j] + g_aux[j]) * r.decay[k] + arriving - b;
            g_aux[j] = b;
            break;
        }
    }
    g[j] = gk;
    return gk;
}

/// Advances the receptors of neuron i by one step (step_receptor) and returns Σ g_r over
/// conductances and Σ g_r·E_r plus the current receptors' currents, so that the synaptic current
/// is second − first · v.
inline std::pair<double, double> step_conductances(const receptor_table& r, double* g, double* g_aux, double* in, std::size_t i) {
    double g_sum = 0, drive = 0;
    for (std::size_t k = 0; k < r.size(); ++k) {
        const double gk = step_receptor(r, g, g_aux, in, i, k);
        if (r.conductance[k]) {
            g_sum += gk;
            drive += gk * r.e_rev_mV[k];
        } else {
            drive += gk;
        }
    }
    return {g_sum, drive};
}

}  // namespace neuroloop::brain
