#pragma once
// Short-term plasticity on a presynaptic spike (equations in brain_spec.hpp, short_term_spec).
#include <cmath>

#include "neuroloop/brain/brain_model.hpp"
#include "neuroloop/brain/brain_state.hpp"

namespace neuroloop::brain {

/// Advances the slots driven by global neuron `pre`, which spiked in `step`, and sets their
/// efficacy for this spike. Called by the partition owning `pre`, before the spike is delivered.
inline void short_term_spike(const brain_model& m, brain_state& s, std::uint32_t pre, std::uint64_t step) {
    const auto& t = m.short_term;
    for (std::uint64_t k = t.pre_row[pre]; k < t.pre_row[pre + 1]; ++k) {
        const std::uint64_t slot = t.pre_slots[k];
        const auto& p = t.projections[t.slot_projection[slot]];
        double u = p.U, r = 1, a = 1;
        if (s.stp_last_step[slot] >= 0) {
            const double gap_ms = static_cast<double>(step - static_cast<std::uint64_t>(s.stp_last_step[slot])) * m.dt_ms;
            const auto relax = [&](double tau) { return tau > 0 ? std::exp(-gap_ms / tau) : 0.0; };
            const double u0 = s.stp_u[slot], r0 = s.stp_r[slot];
            u = p.U + u0 * (1 - p.U) * relax(p.tau_facil_ms);
            r = 1 + (r0 - u0 * r0 - 1) * relax(p.tau_rec_ms);
            a = 1 + (s.stp_a[slot] + p.aug_delta - 1) * relax(p.tau_aug_ms);
        }
        s.stp_u[slot] = u;
        s.stp_r[slot] = r;
        s.stp_a[slot] = a;
        s.stp_efficacy[step & 1][slot] = u * r * a;
        s.stp_last_step[slot] = static_cast<std::int64_t>(step);
    }
}

}  // namespace neuroloop::brain
