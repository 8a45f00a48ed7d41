#pragma once
// What the brain module offers the loop: advance a state, read its spikes and probes.
#include <cstdint>

#include "neuroloop/brain/brain_model.hpp"
#include "neuroloop/brain/brain_state.hpp"
#include "neuroloop/core/thread_team.hpp"

namespace neuroloop::brain {

/// Advances `s` by `n_steps` brain steps on the team, one partition per worker; partitions
/// exchange spikes once per step (the minimum delay). Never allocates. After it returns, each
/// partition's log holds its spikes and bad_neuron flags a non-finite state.
void advance(const brain_model& m, brain_state& s, core::thread_team& team, std::uint64_t n_steps);

/// Calls f(spike) for the recorded spikes of the last advance, sorted by step, then global
/// neuron: a merge of the partition logs, which are each in step order and cover ascending ranges.
template <class F>
void for_each_spike(const brain_state& s, std::uint64_t first_step, std::uint64_t n_steps, F&& f) {
    for (std::uint64_t step = first_step; step < first_step + n_steps; ++step)
        for (auto& part : s.partitions)
            for (std::size_t k = part.log_cursor; k < part.n_log && part.log[k].step == step; ++k, ++part.log_cursor)
                f(part.log[k]);
}

/// Throws core::numerical_error naming the population and neuron if the last advance went non-finite.
void check_finite(const brain_model& m, const brain_state& s);

/// A reward R now (between advances): every synapse under reward-modulated STDP moves by
/// learning_rate · R · eligibility, within its bounds.
void apply_reward(const brain_model& m, brain_state& s, double reward);

/// Current value of a probe.
double read_probe(const brain_model& m, const brain_state& s, const trace_probe& p);
double read_probe(const brain_model& m, const brain_state& s, const synapse_probe& p);

/// One projection's synapses, each as (pre, post) within their populations, its weight now
/// ([nS] or [pA]) and its delay [brain steps].
struct connection_list {
    std::vector<std::uint32_t> pre, post;
    std::vector<double> weight;
    std::vector<std::uint16_t> delay_steps;
};
/// The synapses of the spec's projection `projection`; needs the brain file's
/// record: {connections: true}, else throws std::logic_error.
connection_list connections_of(const brain_model& m, const brain_state& s, std::uint32_t projection);

/// The state column `variable` of `population`, or nullptr.
std::vector<double>* find_column(const brain_model& m, brain_state& s, std::size_t population, const std::string& variable);

}  // namespace neuroloop::brain
