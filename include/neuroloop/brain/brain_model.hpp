#pragma once
// The compiled brain: validated, in canonical units, with flat index tables. Immutable after
// build_brain(), so one model can back many states.
#include <cmath>
#include <cstddef>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "neuroloop/brain/brain_spec.hpp"
#include "neuroloop/brain/neuron_model.hpp"
#include "neuroloop/core/rng.hpp"
#include "neuroloop/core/ticks.hpp"

namespace neuroloop::brain {

namespace nef {
struct ensemble;  // neuroloop/brain/nef.hpp
}

struct population {
    std::string name;
    std::size_t first = 0;       ///< global index of neuron 0
    std::size_t size = 0;
    std::size_t input_base = 0;  ///< index of (neuron 0, receptor 0) in the synaptic input space
    receptor_table receptors;
    std::unique_ptr<neuron_model> model;
    std::map<std::string, distribution> init;
    bool stimulated = false;     ///< some stimulus targets it, so i_ext is recomputed each step
    bool recorded = true;        ///< its spikes go to spikes.csv
    std::vector<std::array<double, 3>> position;  ///< [µm]; all zero without a placement
    std::shared_ptr<const nef::ensemble> ensemble;  ///< set for an NEF ensemble
};

/// All synapses, grouped by global presynaptic neuron (CSR) and, within a row, into segments of
/// one delay, targets ascending within a segment: delivery then reads no per-synapse delay.
/// A target is an index into the synaptic input space: input_base + local · n_receptors + r.
struct synapse_table {
    std::vector<std::uint64_t> row;            ///< size n_neurons + 1, into the segments
    std::vector<std::uint64_t> segment;        ///< size n_segments + 1, into target and weight
    std::vector<std::uint16_t> segment_delay;  ///< [steps], size n_segments
    std::vector<std::uint32_t> target;
    std::vector<float> weight;  ///< [nS] or, onto current receptors, [pA]
    /// per segment: the short-term plasticity slot whose efficacy scales it, or −1
    std::vector<std::int64_t> segment_stp;
    /// per segment: the probability that a spike crosses each of its synapses (1: always)
    std::vector<float> segment_release;
    std::uint64_t release_key = 0;  ///< the counter-based stream of those draws, by (synapse, step)
    std::size_t size() const { return target.size(); }
};

/// STDP, compiled: one rule per plastic projection, each synapse's rule by segment, and for every
/// neuron the plastic synapses that end on it (to potentiate them when it fires).
struct stdp_table {
    struct params {
        bool multiplicative, reward_modulated;
        double a_plus, a_minus, decay_plus_per_step, decay_minus_per_step, w_min, w_max;
        double decay_elig_per_step, learning_rate;
    };
    bool any_reward_modulated() const {
        for (const auto& r : rules)
            if (r.reward_modulated) return true;
        return false;
    }
    std::vector<params> rules;
    std::vector<std::int32_t> segment_rule;  ///< per segment, −1: static
    std::vector<std::uint64_t> in_row;       ///< CSR by global post neuron
    std::vector<std::uint64_t> in_synapse;
    std::vector<std::uint32_t> in_pre;
    std::vector<std::uint32_t> in_rule;
    std::vector<std::uint32_t> input_neuron;  ///< global neuron of each synaptic input
    bool empty() const { return rules.empty(); }
};

/// Short-term plasticity, compiled. A slot is one (plastic projection, presynaptic neuron) pair:
/// all its synapses see the same spike train, so they share u, R and A.
struct short_term_table {
    struct params {
        double U, tau_rec_ms, tau_facil_ms, aug_delta, tau_aug_ms;
    };
    std::vector<params> projections;
    std::vector<std::uint32_t> slot_projection;  ///< per slot
    std::vector<std::uint64_t> pre_row;          ///< CSR by global neuron: the slots it drives
    std::vector<std::uint64_t> pre_slots;
    std::size_t size() const { return slot_projection.size(); }
};

struct stimulus {
    std::string name;
    std::size_t population = 0, first = 0, count = 0;
    double amplitude_pA = 0;
    std::uint64_t start_step = 0, stop_step = 0, width_steps = 0, period_steps = 0;  ///< period 0: a step
    bool probabilistic = false;   ///< probability_pulses: each neuron draws its own pulses
    enum class waveform { constant, sine, noise } wave = waveform::constant;
    double offset_pA = 0, radians_per_step = 0, phase_rad = 0;  ///< sine
    double stdev_pA = 0;                                         ///< noise: amplitude_pA is its mean
    std::uint64_t draw_steps = 1;                                ///< noise: steps between draws
    double initial_probability = 0;
    std::vector<double> initial_value;  ///< a value input of an ensemble when not empty
    std::uint64_t rng_key = 0;
    bool within(std::uint64_t step) const { return step >= start_step && step < stop_step; }
    /// The current of a step, sine or noise in a step where it is active [pA]: one waveform for
    /// all its neurons, drawn counter-based so it is the same for any partition.
    double current_pA(std::uint64_t step) const {
        const std::uint64_t since = step - start_step;
        switch (wave) {
            case waveform::sine: return offset_pA + amplitude_pA * std::sin(radians_per_step * static_cast<double>(since) + phase_rad);
            case waveform::noise: return amplitude_pA + stdev_pA * core::counter_normal(rng_key, since / draw_steps);
            case waveform::constant: break;
        }
        return amplitude_pA;
    }
    /// For steps and pulse trains: the current is on in this step.
    bool active(std::uint64_t step) const {
        return within(step) && (period_steps == 0 || (step - start_step) % period_steps < width_steps);
    }
};

/// One recorded state variable of one neuron.
struct trace_probe {
    std::string name;  ///< brain.<population>[<i>].<variable>
    std::size_t population = 0, neuron = 0;
    int variable = 0;  ///< state column, or −1 − r for the conductance of receptor r
    int current = -1;  ///< ≥ 0: the model's membrane current of that index instead (neuron_model::current)
};

/// One recorded quantity of a projection's synapses: the mean weight or eligibility of `items`
/// (synapse indices), or the short-term state of one slot (items holds the slot).
struct synapse_probe {
    enum class quantity { weight, eligibility, stp_u, stp_r, stp_a, efficacy };
    std::string name;  ///< brain.<projection>.<variable>, or brain.<projection>[<pre>:<post>] / [<pre>]
    quantity q = quantity::weight;
    std::vector<std::uint64_t> items;
    std::int32_t rule = -1;  ///< eligibility: the STDP rule that decays it
};

/// An ensemble's decoded value through a first-order synapse: every spike of neuron i adds
/// jump · decoders[i] to a value that decays by `decay` per step (Nengo's discrete low-pass).
struct decoded_readout {
    std::string name;
    std::size_t population = 0, dimensions = 1;
    std::vector<double> decoders;  ///< [neuron · dimensions + k]
    double decay = 0, jump = 0;
};

/// How a brain is cut over the ranks of an MPI run: this process's rank of `size`, and how many
/// ranks share this machine's memory.
struct rank_layout {
    int rank = 0, size = 1, on_this_node = 1;
};

struct brain_model {
    std::string file;
    double dt_ms = 0.1;
    core::tick dt_ticks = 100;
    std::uint64_t seed = 0;
    std::vector<std::shared_ptr<const channel_table>> channels;  ///< declared in the brain file
    std::vector<population> populations;
    std::size_t n_neurons = 0, n_inputs = 0;
    synapse_table synapses;
    short_term_table short_term;
    stdp_table stdp;
    std::uint16_t max_delay_steps = 1;
    std::vector<stimulus> stimuli;
    std::vector<trace_probe> probes;
    std::vector<synapse_probe> synapse_probes;
    std::vector<decoded_readout> decoded;
    core::tick trace_interval = 1000;
    /// per synapse, the index of its projection in the spec, kept when the brain file's
    /// record: {connections: true} asks (else empty)
    std::vector<std::uint32_t> synapse_projection;
    /// rank k owns neurons [rank_first[k], rank_first[k+1]) and keeps only the synapses onto them
    std::vector<std::size_t> rank_first;
    int rank = 0;
    std::size_t n_ranks() const { return rank_first.size() - 1; }
    /// bytes the synapses of this rank take in model and state, per synapse, and build seconds
    double resident_bytes_per_synapse = 0, build_s = 0;

    /// Index of the stimulus called `name`, or −1.
    int find_stimulus(const std::string& name) const;
    /// Index of the decoded readout called `name`, or −1.
    int find_decoded(const std::string& name) const;
    /// Index of the population called `name`, or −1.
    int find_population(const std::string& name) const;
    /// The population holding global neuron `g`.
    std::size_t population_of(std::size_t g) const;
    /// Index of (neuron g, receptor 0) in the synaptic input space; n_neurons maps to its end.
    std::size_t input_of(std::size_t g) const;
};

/// Validates the spec against the neuron models and draws connectivity from `seed`; on several
/// ranks, this rank's share of the neurons is equal to the others' and it keeps the synapses onto
/// them. Throws core::input_error pointing into the brain file.
brain_model build_brain(const brain_spec& spec, std::uint64_t seed, const rank_layout& ranks = {});

}  // namespace neuroloop::brain
