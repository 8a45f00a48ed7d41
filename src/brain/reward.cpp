#include <algorithm>

#include "neuroloop/brain/brain.hpp"
#include "stdp.hpp"

namespace neuroloop::brain {

void apply_reward(const brain_model& m, brain_state& s, double reward) {
    if (reward == 0 || s.eligibility.empty()) return;
    const auto& syn = m.synapses;
    for (std::size_t seg = 0; seg < m.stdp.segment_rule.size(); ++seg) {
        const std::int32_t rule = m.stdp.segment_rule[seg];
        if (rule < 0) continue;
        const auto& p = m.stdp.rules[static_cast<std::size_t>(rule)];
        if (!p.reward_modulated) continue;
        for (std::uint64_t k = syn.segment[seg]; k < syn.segment[seg + 1]; ++k) {
            const double e = stdp_eligibility(p, s, k, s.step);
            s.weights[k] = static_cast<float>(std::clamp(s.weights[k] + p.learning_rate * reward * e, p.w_min, p.w_max));
        }
    }
}

}  // namespace neuroloop::brain
