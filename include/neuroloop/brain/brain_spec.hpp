#pragma once
// What a brain file says, before validation against the neuron models: every value keeps the
// place it was written, so the build step can point at it.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "neuroloop/core/error.hpp"

namespace neuroloop::brain {

using core::source_loc;

/// A number with the place it came from.
struct param {
    double value = 0;
    source_loc loc;
};
/// Model parameters by name; the neuron model decides which names it knows.
using param_map = std::map<std::string, param>;

/// A constant or a random draw per element.
struct distribution {
    enum class kind { constant, uniform, normal };
    kind k = kind::constant;
    double a = 0;  ///< constant value, uniform low, or normal mean
    double b = 0;  ///< uniform high, or normal standard deviation
    source_loc loc;
};

/// A synaptic input of a population: a conductance with a reversal potential, or a current when
/// e_rev_mV is absent; its time course after a spike is exponential, alpha or dual-exponential.
struct receptor_spec {
    enum class shape { exponential, alpha, dual_exponential };
    std::string name;
    shape kind = shape::exponential;
    double tau_ms = 5;       ///< decay (exponential, dual), or time to peak (alpha)
    double tau_rise_ms = 1;  ///< dual_exponential only
    std::optional<double> e_rev_mV;
    std::string compartment;  ///< compartmental neurons: where it sits (empty: the first)
    source_loc loc;
};

/// A gating particle of a declared channel, raised to `power`: either rates α, β [1/ms] with
/// dx/dt = α(1 − x) − βx, or x∞ and τ [ms] with dx/dt = (x∞ − x)/τ. Each is an expression
/// (muparser syntax) of v [mV], or, for a calcium-gated particle, of ca, the membrane's
/// calcium concentration [µM].
struct gate_spec {
    std::string name;
    int power = 1;
    bool of_calcium = false;
    std::string alpha, beta, inf, tau_ms;
    source_loc loc, alpha_loc, beta_loc, inf_loc, tau_loc;
};

/// A channel declared in the brain file: ḡ Π x^p (E_rev − v), its gates given as expressions.
/// A calcium channel's current fills the membrane's calcium pool.
struct channel_spec {
    std::string name;
    std::vector<gate_spec> gates;
    double e_rev_mV = 0;
    bool calcium = false;
    source_loc loc;
};

/// A declared channel placed in a population's membrane, at a conductance density.
struct channel_use {
    std::string name;
    double g_mS_cm2 = 0;
    std::string compartment;  ///< compartmental neurons: where it sits (empty: the first)
    source_loc loc;
};

/// One compartment of a compartmental neuron (NCS): a membrane of `params` coupled to its parent
/// by a forward conductance (parent → this one) and a reverse one (this one → parent).
struct compartment_spec {
    std::string name, parent;  ///< the first compartment, the soma, has no parent
    param_map params;
    source_loc loc, parent_loc;
};

/// Where a population's neurons sit in 3-D [µm], as NCS lays out layers and columns: a regular
/// grid (a layer is nz = 1), uniformly in a box, or uniformly in a vertical cylinder (a column).
struct placement_spec {
    enum class kind { none, grid, box, column };
    kind k = kind::none;
    std::size_t shape[3] = {1, 1, 1};       ///< grid: neurons along x, y, z (x fastest)
    double spacing_um[3] = {10, 10, 10};     ///< grid
    double size_um[3] = {100, 100, 100};     ///< box
    double radius_um = 50, height_um = 100;  ///< column
    double origin_um[3] = {0, 0, 0};         ///< grid corner, box corner, column base centre
    source_loc loc;
};

struct population_spec {
    std::string name;
    std::size_t size = 0;
    std::optional<double> mean_rate_hz;  ///< its rate in the full-scale network, for a scaled brain's compensation
    std::string model;
    std::string integrator;  ///< empty: the model's default
    param_map params;
    std::map<std::string, distribution> init;  ///< initial value per state variable
    std::vector<receptor_spec> receptors;
    std::vector<std::vector<double>> spike_times_ms;  ///< spike_generator: per neuron
    placement_spec placement;
    std::vector<channel_use> channels;  ///< declared channels added to the membrane (hh, traub_miles, compartmental)
    std::vector<compartment_spec> compartments;  ///< compartmental: soma first, each parent before its children
    source_loc loc, model_loc, integrator_loc, spike_times_loc;
};

enum class connect_rule { all_to_all, one_to_one, fixed_probability, fixed_indegree, fixed_total_number, distance_dependent, explicit_list };

/// Pair-based STDP with traces x_pre (τ+) and y_post (τ−), each +1 per spike. A postsynaptic
/// spike potentiates by A+ · x_pre, a presynaptic one depresses by A− · y_post (pairs in the
/// same step do not count); additive: Δw = ±A · w_max, multiplicative: +A+ (w_max − w), −A− w.
/// Weights stay in [w_min, w_max]. Reward-modulated: the changes go to a per-synapse eligibility
/// trace e (decaying with τ_elig) instead, and a reward R (set by a transfer function) moves the
/// weight by learning_rate · R · e at that moment.
struct stdp_spec {
    bool multiplicative = false;
    bool reward_modulated = false;
    double tau_elig_ms = 1000, learning_rate = 1;
    double a_plus = 0.01, a_minus = 0.012, tau_plus_ms = 20, tau_minus_ms = 20, w_min = 0, w_max = 1;
    source_loc loc;
};

/// Short-term plasticity of a projection: Tsodyks–Markram depression and facilitation with an
/// augmentation term as in NCS. A spike after an interval Δ carries w · u · R · A, where
///   u ← U + u (1 − U) e^{−Δ/τ_facil},  R ← 1 + (R − u R − 1) e^{−Δ/τ_rec},
///   A ← 1 + (A + δ_aug − 1) e^{−Δ/τ_aug},   with u = U, R = 1, A = 1 at the first spike.
/// A time constant of 0 switches its term off.
struct short_term_spec {
    double U = 0.5, tau_rec_ms = 0, tau_facil_ms = 0, aug_delta = 0, tau_aug_ms = 0;
    source_loc loc;
};

struct projection_spec {
    std::string name;
    std::string pre, post, receptor;
    connect_rule rule = connect_rule::all_to_all;
    double probability = 1;      ///< fixed_probability; distance_dependent: at distance 0
    std::size_t indegree = 0;    ///< fixed_indegree: presynaptic partners of each target, distinct
    /// fixed_total_number: synapses drawn, each (pre, post) uniform, a pair possibly more than once
    /// (NEST's multapses); 0 with `probability` set: as many as give that pairwise probability
    std::size_t n_synapses = 0;
    double sigma_um = 100;       ///< distance_dependent: p(d) = p · e^{−d²/2σ²} (gaussian) or p · e^{−d/σ}
    bool gaussian = true;
    double max_distance_um = 1e300;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;  ///< explicit_list: (pre, post)
    /// explicit_list: a weight and a delay per pair, in the order of `pairs`, where the file gives
    /// them ([pre, post, weight, delay_ms]); empty: drawn from `weight` and `delay_ms`
    std::vector<double> pair_weight, pair_delay_ms;
    bool allow_self = true;
    distribution weight;     ///< [nS] onto a conductance receptor, [pA] onto a current one
    bool weight_in_pA = false;  ///< written as weight_pA
    std::optional<short_term_spec> short_term;
    std::optional<stdp_spec> stdp;
    /// each spike crosses each synapse with this probability (PyNN's SimpleStochasticSynapse)
    double release_probability = 1;
    distribution delay_ms;
    std::vector<float> weight_matrix;  ///< all_to_all with a weight per pair [pre · n_post + post] (NEF connections)
    source_loc loc, pre_loc, post_loc, receptor_loc;
};

/// Injected current into neurons [first, first+count) of a population between start_ms and
/// stop_ms: a step; a pulse train of width_ms every period_ms; or probability pulses, where every
/// period_ms each neuron starts a pulse of width_ms with its own probability (NCS's input from a
/// spike-probability vector, which a transfer function sets while the trial runs).
struct stimulus_spec {
    enum class kind { step, pulse_train, probability_pulses, value, sine, noise };
    std::string name, target;
    kind k = kind::step;
    std::size_t first = 0;
    std::optional<std::size_t> count;  ///< all neurons from `first` when absent
    double amplitude_nA = 0, start_ms = 0, stop_ms = 1e300, width_ms = 1, period_ms = 0;
    double probability = 0;  ///< probability_pulses: the initial probability of every neuron
    /// sine: amplitude_nA · sin(2π frequency_hz (t − start) + phase_deg) + offset_nA (PyNN's ACSource)
    double offset_nA = 0, frequency_hz = 0, phase_deg = 0;
    /// noise: mean_nA + stdev_nA · N(0, 1), a new draw every interval_ms (PyNN's NoisyCurrentSource)
    double mean_nA = 0, stdev_nA = 0, interval_ms = 0;
    std::vector<double> value;  ///< value: the initial vector fed into an ensemble, which transfer functions set
    source_loc loc, target_loc;
};

/// A state variable sampled every trace_interval_ms into traces.csv: of some neurons of a
/// population, or of a projection's synapses — `weight` or `eligibility`, averaged over the
/// projection or given per (pre, post) pair, and `stp_u`, `stp_R`, `stp_A` or `efficacy` per
/// presynaptic neuron in `neurons` (the values its last spike used).
struct trace_spec {
    std::string population, projection, variable;
    std::vector<std::size_t> neurons;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    source_loc loc;
};

/// What an NEF readout computes from the vector x an ensemble represents: x itself; one muparser
/// expression of x0, x1, … per output; or a function known only at sample points, fitted from
/// (x, y) pairs.
struct nef_function_spec {
    enum class kind { identity, expressions, samples };
    kind k = kind::identity;
    std::vector<std::string> expressions;
    std::vector<std::vector<double>> sample_x, sample_y;
    source_loc loc;
};

/// An NEF ensemble of Nengo LIF neurons; the defaults are Nengo's.
struct ensemble_spec {
    std::string name;
    std::size_t neurons = 100, dimensions = 1;
    double radius = 1;
    double max_rate_lo_hz = 200, max_rate_hi_hz = 400;
    double intercept_lo = -1, intercept_hi = 0.9;
    double tau_rc_ms = 20, tau_ref_ms = 2;
    source_loc loc;
};

/// A decoded connection: the function of `pre`'s value, times `transform`, low-pass filtered by
/// the synapse, added to dimensions `to_dims` of `post`'s value (all of them, in order, if empty).
struct connection_spec {
    std::string name, pre, post;
    std::vector<std::size_t> to_dims;
    double transform = 1, synapse_ms = 5;
    nef_function_spec function;
    source_loc loc, pre_loc, post_loc, to_dims_loc;
};

/// A decoded value of an ensemble through a synapse, recorded into traces.csv as
/// brain.<name>.decoded[k] and read by the transfer function decoded_readout.
struct decoded_spec {
    std::string name, ensemble;
    double synapse_ms = 5;
    nef_function_spec function;
    source_loc loc;
};

struct record_spec {
    std::vector<std::string> spike_populations;  ///< empty: all populations
    std::vector<source_loc> spike_locs;
    std::vector<trace_spec> traces;
    std::vector<decoded_spec> decoded;
    double trace_interval_ms = 1;
    /// keep each synapse's projection, so that a projection's connections can be listed after the
    /// build (the PyNN backend's Projection.get); costs 4 bytes a synapse
    bool connections = false;
    source_loc loc;
};

struct brain_spec {
    std::string file;
    /// Scales neurons and in-degrees alike; the input this removes is replaced by DC (brain/scale.hpp)
    double scale = 1;
    source_loc scale_loc;
    std::vector<std::string> channel_files;  ///< the channel libraries it loaded (channel_files)
    double dt_ms = 0.1;
    source_loc dt_loc;
    std::vector<channel_spec> channels;
    std::vector<population_spec> populations;
    std::vector<projection_spec> projections;
    std::vector<stimulus_spec> stimuli;
    std::vector<ensemble_spec> ensembles;
    std::vector<connection_spec> connections;
    record_spec record;
};

}  // namespace neuroloop::brain
