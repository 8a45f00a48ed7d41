#pragma once
// Every mutable number of a brain, as structure of arrays, built from a model. Copyable: a copy
// is a checkpoint. Nothing here is resized after construction, so the step never allocates.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "neuroloop/brain/brain_model.hpp"

namespace neuroloop::brain {

struct population_state {
    std::vector<std::vector<double>> vars;  ///< [state column][neuron]
    std::vector<double> g;                  ///< [neuron · n_receptors + r]
    std::vector<double> g_aux;              ///< second receptor state (alpha, dual-exponential), same layout
    std::vector<double> i_ext;              ///< [pA]
    std::vector<std::int32_t> refractory;
};

/// A spike: brain step and global neuron index.
struct spike {
    std::uint64_t step;
    std::uint32_t neuron;
};

struct rank_exchange;  // neuroloop/brain/rank_exchange.hpp

/// A contiguous range of global neurons advanced by one worker. On several ranks another rank's
/// neurons are one partition here, a ghost that no worker advances: the spike exchange fills its
/// spike buffers and log.
struct alignas(64) partition {  // own cache lines: workers update their counters per spike
    std::size_t begin = 0, end = 0;
    std::vector<std::uint32_t> fired[2];  ///< global indices fired this step, by step parity
    std::size_t n_fired[2] = {0, 0};
    std::vector<std::uint32_t> scratch;   ///< local indices from the model
    std::vector<spike> log;               ///< spikes of the current advance, in step order
    std::size_t n_log = 0;
    mutable std::size_t log_cursor = 0;   ///< read position of for_each_spike
    std::size_t decoded_cursor = 0;       ///< read position of the decoded readouts' update
    std::uint64_t events = 0;             ///< synaptic events delivered into this partition
    std::int64_t bad_neuron = -1;         ///< first neuron with a non-finite state, or −1
};

struct brain_state {
    /// Fresh state with initial values drawn from the model's seed, this rank's neurons split into
    /// `n_partitions`. Every rank holds every neuron's state; only its own neurons are advanced.
    brain_state(const brain_model& m, std::size_t n_partitions, std::size_t max_steps_per_advance);

    std::vector<population_state> populations;
    std::vector<double> ring;  ///< synaptic input [slot · n_inputs + input], slot = step mod (max delay + 1)
    std::size_t ring_slots = 2;
    std::vector<partition> partitions;  ///< in order of their neurons, this rank's and the ghosts
    std::size_t first_local = 0, n_local = 1;  ///< this rank's partitions, advanced by workers 0 … n_local − 1
    /// on several ranks, what they exchange (else null); shared by copies, which do not advance apart
    std::shared_ptr<rank_exchange> exchange;
    /// [segment · (n_local − 1) + k − 1], k = 1 … n_local − 1: the offset within the segment of its
    /// first synapse onto local partition k or later, so a worker finds its share of a spike's
    /// synapses without searching. A rank keeps only synapses onto its own neurons, so local
    /// partition 0 starts each segment and the last ends it: one worker needs no split at all.
    std::vector<std::uint32_t> split;
    /// short-term plasticity per slot; efficacy u·R·A of the slot's spike in a step of each
    /// parity, double-buffered like the spike buffers: delivery of step n reads [n mod 2] while
    /// the owner may already write step n+1's
    std::vector<double> stp_u, stp_r, stp_a, stp_efficacy[2];
    std::vector<std::int64_t> stp_last_step;  ///< −1 before the first spike
    /// probability pulses, per stimulus and its neurons: the probability (set by transfer
    /// functions) and the step at which the current pulse ends
    std::vector<std::vector<double>> stimulus_probability;
    std::vector<std::vector<std::uint64_t>> pulse_end;
    /// value inputs of ensembles, per stimulus (empty for others): set by transfer functions
    std::vector<std::vector<double>> stimulus_value;
    /// decoded readouts' current values, per readout
    std::vector<std::vector<double>> decoded;
    std::vector<float> weights;  ///< every synapse's weight when STDP changes them; empty: the model's
    /// STDP traces per (rule, neuron): value just after the last spike, and its step (−1: none)
    std::vector<double> trace_pre, trace_post;
    std::vector<std::int64_t> trace_step;
    /// reward-modulated STDP, per synapse: eligibility just after its last change, and that step
    std::vector<double> eligibility;
    std::vector<std::int64_t> eligibility_step;
    std::uint64_t step = 0;    ///< brain steps completed
    std::size_t max_steps_per_advance = 1;  ///< capacity of the partition logs
};

/// Carries the dynamics of `from` (membranes, synaptic input in flight, plasticity, the step)
/// into `to`, a state of a brain rebuilt with other parameters, weights, stimuli or spike times
/// but the same neurons and synapses: a simulation goes on with a changed model (PyNN's set()
/// between runs). Stimulus state stays `to`'s. Throws std::invalid_argument naming what differs.
void adopt_dynamics(brain_state& to, const brain_state& from);

}  // namespace neuroloop::brain
