#pragma once
// The in-run reference of `neuroloop bench`'s brain entries: the same network written as the
// plainest loop over structure-of-arrays state (no partitions, ring, recorders or virtual calls),
// timed in the same process as the entry. NeuroLoop's time over this one is a cost ratio that
// stays put when the machine changes, where steps/s do not.
#include <cstdint>
#include <string>
#include <vector>

#include "neuroloop/brain/brain_model.hpp"
#include "neuroloop/brain/brain_spec.hpp"

namespace neuroloop::app {

struct bare_state;

struct reference_run {
    double wall_s = 0;
    std::uint64_t neuron_updates = 0, synaptic_events = 0, spikes = 0;
};

/// Conductance LIF (Euler or exponential Euler) and Traub–Miles HH (exponential Euler) with
/// exponential conductances, static synapses of one step's delay, no stimuli: COBA and COBAHH.
class brain_reference {
public:
    /// Reads sizes, receptors, connectivity and initial state from the built model `m` and the
    /// membrane parameters from `spec` (with the models' defaults). Check unsupported() before run().
    brain_reference(const brain::brain_spec& spec, const brain::brain_model& m);
    /// Empty when the network has a bare loop, else why it has none.
    const std::string& unsupported() const { return why_not_; }
    /// Runs `duration_s` from the model's initial state on `threads` threads and times it.
    reference_run run(double duration_s, std::size_t threads) const;

private:
    enum class kind { lif_euler, lif_exponential_euler, traub_miles };
    struct group {  // one population's membrane constants
        kind k = kind::lif_euler;
        std::size_t first = 0, size = 0;
        double c = 0, g_l = 0, e_l = 0, v_th = 0, v_reset = 0;  // LIF; c, g_l, e_l and v_th for HH too
        std::int32_t ref_steps = 0;
        double g_na = 0, g_k = 0, e_na = 0, e_k = 0, v_t = 0;  // Traub–Miles
    };
    template <std::size_t R>
    std::size_t step_group(const group& p, std::size_t lo, std::size_t hi, const bare_state& s, std::uint32_t* fired) const;
    void read_groups(const brain::brain_spec& spec, const brain::brain_model& m);
    void read_synapses(const brain::brain_model& m);
    void read_initial_state(const brain::brain_model& m);

    std::string why_not_;
    double dt_ms_ = 0.1;
    std::size_t n_ = 0;  // neurons
    std::vector<group> groups_;
    std::vector<double> decay_, e_rev_;  // per receptor, shared by every population
    // synapses by presynaptic neuron; a target is receptor · n + postsynaptic neuron
    std::vector<std::uint64_t> row_;
    std::vector<std::uint32_t> target_;
    std::vector<float> weight_;
    // initial state, [neuron] and [receptor · n + neuron]
    std::vector<double> v0_, m0_, h0_, n0_, g0_;
};

}  // namespace neuroloop::app
