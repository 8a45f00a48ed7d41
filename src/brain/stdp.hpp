#pragma once
// Pair-based STDP with traces (equations in brain_spec.hpp, stdp_spec). Traces are event-driven:
// each keeps its value just after the neuron's last spike and is decayed when read.
//   neuron phase (owner of the spiking neuron): stdp_spike() bumps its traces
//   delivery phase (owner of the targets): stdp_depression() on each delivered plastic synapse,
//     then stdp_potentiate() on the synapses ending on the worker's own neurons that fired
// Every synapse is changed only by the worker owning its target, and traces are written only in
// the neuron phase and read only in the delivery phase, so no two workers race.
#include <algorithm>
#include <cmath>

#include "neuroloop/brain/brain_model.hpp"
#include "neuroloop/brain/brain_state.hpp"

namespace neuroloop::brain {

/// A trace of neuron g under `rule` at `step`, excluding a spike in that very step.
inline double stdp_trace(const brain_model& m, const brain_state& s, const std::vector<double>& trace, double decay,
                         std::size_t rule, std::uint32_t g, std::uint64_t step) {
    const std::size_t at = rule * m.n_neurons + g;
    const std::int64_t last = s.trace_step[at];
    if (last < 0) return 0;
    const double value = trace[at] - (static_cast<std::uint64_t>(last) == step ? 1.0 : 0.0);
    return value * std::pow(decay, static_cast<double>(step - static_cast<std::uint64_t>(last)));
}

inline void stdp_spike(const brain_model& m, brain_state& s, std::uint32_t g, std::uint64_t step) {
    for (std::size_t r = 0; r < m.stdp.rules.size(); ++r) {
        const auto& p = m.stdp.rules[r];
        const std::size_t at = r * m.n_neurons + g;
        s.trace_pre[at] = stdp_trace(m, s, s.trace_pre, p.decay_plus_per_step, r, g, step) + 1;
        s.trace_post[at] = stdp_trace(m, s, s.trace_post, p.decay_minus_per_step, r, g, step) + 1;
        s.trace_step[at] = static_cast<std::int64_t>(step);
    }
}

/// Eligibility of synapse k at `step`.
inline double stdp_eligibility(const stdp_table::params& p, const brain_state& s, std::size_t k, std::uint64_t step) {
    return s.eligibility[k] * std::pow(p.decay_elig_per_step, static_cast<double>(step - static_cast<std::uint64_t>(s.eligibility_step[k])));
}

/// Applies an STDP change dw to synapse k: to its weight, or under reward modulation to its eligibility.
inline void stdp_change(const stdp_table::params& p, brain_state& s, std::size_t k, double dw, std::uint64_t step) {
    if (!p.reward_modulated) {
        s.weights[k] = static_cast<float>(std::clamp(s.weights[k] + dw, p.w_min, p.w_max));
        return;
    }
    s.eligibility[k] = stdp_eligibility(p, s, k, step) + dw;
    s.eligibility_step[k] = static_cast<std::int64_t>(step);
}

/// The change a presynaptic spike makes to a synapse of weight w onto a neuron with post trace y.
inline double stdp_depression(const stdp_table::params& p, double w, double y) {
    return -(p.multiplicative ? p.a_minus * w * y : p.a_minus * p.w_max * y);
}

/// Potentiates the plastic synapses ending on neuron `post`, which fired in `step`.
inline void stdp_potentiate(const brain_model& m, brain_state& s, std::uint32_t post, std::uint64_t step) {
    const auto& t = m.stdp;
    for (std::uint64_t k = t.in_row[post]; k < t.in_row[post + 1]; ++k) {
        const auto& p = t.rules[t.in_rule[k]];
        const double x = stdp_trace(m, s, s.trace_pre, p.decay_plus_per_step, t.in_rule[k], t.in_pre[k], step);
        const double w = s.weights[t.in_synapse[k]];
        stdp_change(p, s, t.in_synapse[k], p.multiplicative ? p.a_plus * (p.w_max - w) * x : p.a_plus * p.w_max * x, step);
    }
}

}  // namespace neuroloop::brain
