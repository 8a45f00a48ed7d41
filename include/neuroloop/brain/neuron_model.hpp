#pragma once
// The interface every neuron model implements, and the registry that finds a model by name.
// A new model is one file in src/brain/neurons/ plus one line in its registry list.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "neuroloop/brain/brain_spec.hpp"
#include "neuroloop/brain/channel.hpp"

namespace neuroloop::brain {

namespace nef {
struct ensemble;
}

/// Most state columns a model may have.
inline constexpr std::size_t max_state_columns = 64;

/// The neurons [begin, end) of one population that one worker advances by one dt. Columns are
/// indexed by the population-local neuron index.
struct neuron_block {
    std::size_t begin = 0, end = 0;
    double* const* vars = nullptr;   ///< state columns, in state_names() order
    double* g = nullptr;             ///< receptor conductances [nS] or currents [pA], [i * n_receptors + r]
    double* g_aux = nullptr;         ///< second state of alpha and dual-exponential receptors, same layout
    double* input = nullptr;         ///< increments arriving this step, same layout; the model adds and zeroes them
    const double* i_ext = nullptr;   ///< injected current [pA]
    std::int32_t* refractory = nullptr;  ///< whole steps of refractoriness left
    std::uint64_t step = 0;          ///< brain step being computed
    std::uint32_t* fired = nullptr;  ///< out: local indices of neurons that spiked, ascending
    std::size_t n_fired = 0;         ///< out
};

/// The receptors of a population, compiled: propagators, reversal potentials, kinds.
struct receptor_table {
    std::vector<std::string> names;
    std::vector<receptor_spec::shape> shape;
    std::vector<double> decay;       ///< exp(−dt/τ)
    std::vector<double> decay_rise;  ///< exp(−dt/τ_rise) (dual), dt/τ (alpha)
    std::vector<double> jump;        ///< what one unit of weight adds: 1, e (alpha), peak normalisation (dual)
    std::vector<double> e_rev_mV;    ///< 0 for a current receptor
    std::vector<bool> conductance;   ///< false: a current receptor
    std::vector<std::string> compartment;  ///< compartmental neurons: where each sits (empty: the first)
    std::size_t size() const { return names.size(); }
    /// Every receptor an exponential conductance: the models' vectorised path applies.
    bool all_exponential_conductances() const;
};

/// A declared channel placed in a membrane.
struct placed_channel {
    std::shared_ptr<const channel_table> table;
    double g_mS_cm2;
    std::string compartment;  ///< compartmental neurons: where it sits (empty: the first)
    source_loc loc;
};

/// What a model factory is given.
struct model_args {
    const population_spec& spec;
    double dt_ms;
    const receptor_table& receptors;
    std::uint64_t rng_key;  ///< the population's counter-based random stream
    std::vector<placed_channel> channels = {};  ///< declared channels of spec.channels, resolved
    const nef::ensemble* ensemble = nullptr;    ///< the drawn ensemble, for an NEF population
};

class neuron_model {
public:
    virtual ~neuron_model() = default;
    /// Names of the state columns, e.g. {"v"}; the first is the one reports call the membrane potential.
    virtual const std::vector<std::string>& state_names() const = 0;
    /// Value of each state column before `init` distributions apply.
    virtual std::vector<double> default_state() const = 0;
    /// True for models whose membrane takes declared channels (population key `channels`).
    virtual bool takes_channels() const { return false; }
    /// True for spike sources (Poisson, given times) that do not integrate a membrane.
    virtual bool is_source() const { return false; }
    /// Names of the membrane currents the model can report, e.g. {"i_Na", "i_K"} [pA, inward +].
    virtual const std::vector<std::string>& current_names() const {
        static const std::vector<std::string> none;
        return none;
    }
    /// Membrane current k of neuron i at the present state.
    virtual double current(std::size_t /*k*/, const double* const* /*vars*/, std::size_t /*i*/) const { return 0; }
    /// Advances the block by one dt and lists the neurons that spiked. Never allocates or throws.
    virtual void advance(neuron_block& b) const = 0;
};

using neuron_factory = std::function<std::unique_ptr<neuron_model>(const model_args&)>;

/// Names of all registered neuron models.
std::vector<std::string> neuron_model_names();
/// Builds the model named in args.spec.model; throws input_error at spec.model_loc if unknown.
std::unique_ptr<neuron_model> make_neuron_model(const model_args& args);

}  // namespace neuroloop::brain
