#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "brain_ranks.hpp"
#include "connect.hpp"
#include "nef_build.hpp"
#include "placement.hpp"
#include "scale.hpp"
#include "neuroloop/brain/brain_model.hpp"
#include "neuroloop/brain/nef.hpp"
#include "neuroloop/core/memory_budget.hpp"
#include "neuroloop/core/rng.hpp"
#include "neuroloop/core/suggest.hpp"

namespace neuroloop::brain {

using core::input_error;

bool receptor_table::all_exponential_conductances() const {
    for (std::size_t k = 0; k < size(); ++k)
        if (shape[k] != receptor_spec::shape::exponential || !conductance[k]) return false;
    return true;
}

int brain_model::find_stimulus(const std::string& name) const {
    for (std::size_t i = 0; i < stimuli.size(); ++i)
        if (stimuli[i].name == name) return static_cast<int>(i);
    return -1;
}

int brain_model::find_decoded(const std::string& name) const {
    for (std::size_t i = 0; i < decoded.size(); ++i)
        if (decoded[i].name == name) return static_cast<int>(i);
    return -1;
}

int brain_model::find_population(const std::string& name) const {
    for (std::size_t i = 0; i < populations.size(); ++i)
        if (populations[i].name == name) return static_cast<int>(i);
    return -1;
}

std::size_t brain_model::population_of(std::size_t g) const {
    std::size_t p = 0;
    while (p + 1 < populations.size() && populations[p + 1].first <= g) ++p;
    return p;
}

std::size_t brain_model::input_of(std::size_t g) const {
    if (g >= n_neurons) return n_inputs;
    const auto& pop = populations[population_of(g)];
    return pop.input_base + (g - pop.first) * pop.receptors.size();
}

namespace {

std::vector<std::string> population_names(const brain_model& m) {
    std::vector<std::string> names;
    for (const auto& p : m.populations) names.push_back(p.name);
    return names;
}

std::size_t require_population(const brain_model& m, const std::string& name, const source_loc& loc) {
    const int i = m.find_population(name);
    if (i < 0)
        throw input_error(loc, fmt::format("no population named '{}'{}", name, core::did_you_mean(name, population_names(m))),
                          "one of " + core::one_of(population_names(m)));
    return static_cast<std::size_t>(i);
}

std::uint64_t steps_of(double ms, double dt_ms) { return static_cast<std::uint64_t>(std::llround(ms / dt_ms)); }

void add_receptor(receptor_table& t, const receptor_spec& r, double dt) {
    using shape = receptor_spec::shape;
    double rise = 0, jump = 1;
    if (r.kind == shape::alpha) {
        rise = dt / r.tau_ms;
        jump = std::exp(1.0);  // peak of w at t = τ
    } else if (r.kind == shape::dual_exponential) {
        if (!(r.tau_rise_ms < r.tau_ms))
            throw input_error(r.loc, fmt::format("receptor '{}': tau_rise_ms {} is not below tau_ms {}", r.name, r.tau_rise_ms, r.tau_ms),
                              "tau_rise_ms < tau_ms");
        rise = std::exp(-dt / r.tau_rise_ms);
        const double t_peak = r.tau_ms * r.tau_rise_ms / (r.tau_ms - r.tau_rise_ms) * std::log(r.tau_ms / r.tau_rise_ms);
        jump = 1 / (std::exp(-t_peak / r.tau_ms) - std::exp(-t_peak / r.tau_rise_ms));  // peak of w
    }
    t.names.push_back(r.name);
    t.shape.push_back(r.kind);
    t.decay.push_back(std::exp(-dt / r.tau_ms));
    t.decay_rise.push_back(rise);
    t.jump.push_back(jump);
    t.e_rev_mV.push_back(r.e_rev_mV.value_or(0));
    t.conductance.push_back(r.e_rev_mV.has_value());
    t.compartment.push_back(r.compartment);
}

std::shared_ptr<const channel_table> find_channel(const brain_model& m, const channel_use& use) {
    std::vector<std::string> names;
    for (const auto& c : m.channels) {
        if (c->name == use.name) return c;
        names.push_back(c->name);
    }
    throw input_error(use.loc, fmt::format("no channel named '{}'{}", use.name, core::did_you_mean(use.name, names)),
                      names.empty() ? "a channel declared under `channels:`" : "one of " + core::one_of(names));
}

void build_populations(const brain_spec& spec, brain_model& m, const std::map<std::string, std::shared_ptr<const nef::ensemble>>& ensembles) {
    for (const auto& ps : spec.populations) {
        if (m.find_population(ps.name) >= 0)
            throw input_error(ps.loc, fmt::format("population '{}' is defined twice", ps.name), "unique population names");
        population p;
        p.name = ps.name;
        p.first = m.n_neurons;
        p.size = ps.size;
        p.input_base = m.n_inputs;
        for (const auto& r : ps.receptors) {
            if (std::find(p.receptors.names.begin(), p.receptors.names.end(), r.name) != p.receptors.names.end())
                throw input_error(r.loc, fmt::format("receptor '{}' is defined twice", r.name), "unique receptor names");
            add_receptor(p.receptors, r, spec.dt_ms);
        }
        m.populations.push_back(std::move(p));
        auto& built = m.populations.back();
        if (auto e = ensembles.find(ps.name); e != ensembles.end()) built.ensemble = e->second;
        model_args args{ps, spec.dt_ms, built.receptors, core::stream_key(m.seed, "population." + ps.name)};
        args.ensemble = built.ensemble.get();
        for (const auto& use : ps.channels) args.channels.push_back({find_channel(m, use), use.g_mS_cm2, use.compartment, use.loc});
        built.model = make_neuron_model(args);
        if (!ps.channels.empty() && !built.model->takes_channels())
            throw input_error(ps.channels.front().loc, fmt::format("model '{}' takes no declared channels", ps.model),
                              "a model with a Hodgkin–Huxley membrane (hh, traub_miles, compartmental)");
        const auto& vars = built.model->state_names();
        if (vars.size() > max_state_columns)
            throw input_error(ps.loc, fmt::format("population '{}' has {} state variables", ps.name, vars.size()),
                              fmt::format("at most {} (fewer declared gates)", max_state_columns));
        for (const auto& [var, dist] : ps.init)
            if (var != "g" && var.rfind("g_", 0) != 0 && std::find(vars.begin(), vars.end(), var) == vars.end())
                throw input_error(dist.loc, fmt::format("'{}' has no state variable '{}'{}", ps.model, var, core::did_you_mean(var, vars)),
                                  "one of " + core::one_of(vars));
        built.init = ps.init;
        built.position = place(ps, m.seed);
        m.n_neurons += ps.size;
        m.n_inputs += ps.size * built.receptors.size();
    }
}

void check_projections(const brain_spec& spec, const brain_model& m) {
    std::vector<std::string> seen;
    for (const auto& p : spec.projections) {
        if (std::find(seen.begin(), seen.end(), p.name) != seen.end())
            throw input_error(p.loc, fmt::format("projection '{}' is defined twice", p.name), "unique projection names");
        seen.push_back(p.name);
        require_population(m, p.pre, p.pre_loc);
        const auto& post = m.populations[require_population(m, p.post, p.post_loc)];
        const auto& names = post.receptors.names;
        if (std::find(names.begin(), names.end(), p.receptor) == names.end())
            throw input_error(p.receptor_loc,
                              fmt::format("population '{}' has no receptor '{}'{}", p.post, p.receptor, core::did_you_mean(p.receptor, names)),
                              names.empty() ? "a population with receptors" : "one of " + core::one_of(names));
        const std::size_t r = static_cast<std::size_t>(std::find(names.begin(), names.end(), p.receptor) - names.begin());
        if (post.ensemble && p.weight_matrix.empty())
            throw input_error(p.post_loc, fmt::format("'{}' is an ensemble, which takes decoded connections only", p.post),
                              "a connection under `connections:` from another ensemble");
        if (post.receptors.conductance[r] == p.weight_in_pA)
            throw input_error(p.weight.loc,
                              fmt::format("receptor '{}' of '{}' is a {}", p.receptor, p.post, p.weight_in_pA ? "conductance" : "current"),
                              p.weight_in_pA ? "weight_nS for a conductance receptor" : "weight_pA for a receptor without e_rev_mV");
    }
}

// the longest delay a projection draws, in ms: a normal distribution's mean + 5 sd
double longest_delay_ms(const distribution& d) {
    switch (d.k) {
        case distribution::kind::constant: return d.a;
        case distribution::kind::uniform: return d.b;
        case distribution::kind::normal: return d.a + 5 * d.b;
    }
    return d.a;
}

// A synapse holds its delay in 16 bits of time steps (connect()), and a brain's delay ring as
// many steps as its longest delay: a delay outside [1, 65535] steps is refused at it, not clamped.
// Returns the longest delay in steps.
std::uint32_t check_delays(const brain_spec& spec) {
    constexpr double most_steps = 65535;
    std::uint32_t longest = 1;
    for (const auto& p : spec.projections) {
        const double d_min = p.delay_ms.a;  // constant value or uniform low
        if (p.delay_ms.k != distribution::kind::normal && d_min < spec.dt_ms - 1e-12)
            throw input_error(p.delay_ms.loc, fmt::format("delay below one time step (got {} ms)", d_min),
                              fmt::format("delay_ms >= dt_ms = {}", spec.dt_ms));
        const double steps = std::round(longest_delay_ms(p.delay_ms) / spec.dt_ms);
        if (!(steps <= most_steps))
            throw input_error(p.delay_ms.loc,
                              fmt::format("a delay of up to {:.6g} ms, longer than the {} time steps of {} ms a synapse holds", longest_delay_ms(p.delay_ms), most_steps, spec.dt_ms),
                              fmt::format("delays up to {:.6g} ms (for a normal distribution, mean + 5 sd)", most_steps * spec.dt_ms));
        longest = std::max(longest, static_cast<std::uint32_t>(steps));
        for (const double d : p.pair_delay_ms) {
            if (!(d >= spec.dt_ms - 1e-12 && d <= most_steps * spec.dt_ms))
                throw input_error(p.loc, fmt::format("a pair's delay of {:.6g} ms is outside one to {} time steps of {} ms", d, most_steps, spec.dt_ms),
                                  fmt::format("delays from {} to {:.6g} ms", spec.dt_ms, most_steps * spec.dt_ms));
            longest = std::max(longest, static_cast<std::uint32_t>(std::round(d / spec.dt_ms)));
        }
    }
    return longest;
}

// Rough peak bytes, counted before anything is allocated. A neuron: state variables (a typical
// membrane has up to 16), per receptor its conductance, auxiliary state and delay ring, bookkeeping
// (input current, refractory count, spike flags, position). A synapse: bytes_per_synapse.
constexpr double bytes_per_neuron = 8.0 * (16 + 8), bytes_per_receptor = 8.0 * 4;

double expected_synapses(const projection_spec& p, double n_pre, double n_post) {
    switch (p.rule) {
        case connect_rule::all_to_all: return n_pre * n_post;
        case connect_rule::one_to_one: return n_pre;
        case connect_rule::fixed_probability:
        case connect_rule::distance_dependent: return std::min(p.probability, 1.0) * n_pre * n_post;
        case connect_rule::fixed_indegree: return static_cast<double>(p.indegree) * n_post;
        case connect_rule::fixed_total_number: return static_cast<double>(p.n_synapses);
        case connect_rule::explicit_list: return static_cast<double>(p.pairs.size());
    }
    return 0;
}

// refuses a brain too large to build, naming the population or projection that makes it so. On
// several ranks each keeps every neuron's state but a share of the synapses, and the ranks on one
// machine share its memory.
void check_memory(const brain_spec& spec, double& total, const rank_layout& ranks, std::uint32_t longest_delay_steps) {
    const double node = ranks.on_this_node, synapse_share = node / ranks.size;
    std::map<std::string, double> sizes;
    double inputs = 0;
    for (const auto& ps : spec.populations) {
        sizes[ps.name] = static_cast<double>(ps.size);
        inputs += static_cast<double>(ps.size * ps.receptors.size());
        const double bytes = node * static_cast<double>(ps.size) * (bytes_per_neuron + bytes_per_receptor * static_cast<double>(ps.receptors.size()));
        core::reserve_memory(total, bytes, ps.loc, fmt::format("population '{}' of {} neurons", core::echo(ps.name), ps.size));
    }
    // the delay ring: every receptor's input for each step up to the longest delay (brain_state)
    if (const auto longest = std::max_element(spec.projections.begin(), spec.projections.end(),
                                              [](const auto& a, const auto& b) { return longest_delay_ms(a.delay_ms) < longest_delay_ms(b.delay_ms); });
        longest != spec.projections.end())
        core::reserve_memory(total, node * inputs * (longest_delay_steps + 1.0) * 8, longest->delay_ms.loc,
                             fmt::format("delays of up to {} steps (projection '{}'), held for all {:.3g} synaptic inputs", longest_delay_steps, core::echo(longest->name), inputs));
    for (const auto& p : spec.projections) {
        const auto pre = sizes.find(p.pre), post = sizes.find(p.post);
        if (pre == sizes.end() || post == sizes.end()) continue;  // check_projections names it
        const double n = expected_synapses(p, pre->second, post->second);
        core::reserve_memory(total, synapse_share * n * bytes_per_synapse, p.loc, fmt::format("projection '{}' with about {:.3g} synapses", core::echo(p.name), n));
    }
}

void build_stimuli(const brain_spec& spec, brain_model& m) {
    for (const auto& st : spec.stimuli) {
        stimulus s;
        s.name = st.name;
        if (m.find_stimulus(st.name) >= 0)
            throw input_error(st.loc, fmt::format("stimulus '{}' is defined twice", st.name), "unique stimulus names");
        s.population = require_population(m, st.target, st.target_loc);
        auto& pop = m.populations[s.population];
        const std::size_t count = st.count.value_or(pop.size > st.first ? pop.size - st.first : 0);
        if (st.first + count > pop.size || count == 0)
            throw input_error(st.loc, fmt::format("neurons [{}, {}) outside population '{}' of {}", st.first, st.first + count, st.target, pop.size),
                              fmt::format("a range within [0, {})", pop.size));
        s.first = st.first;
        s.count = count;
        s.amplitude_pA = st.amplitude_nA * 1000;
        s.start_step = steps_of(st.start_ms, m.dt_ms);
        s.stop_step = st.stop_ms > 1e200 ? UINT64_MAX : steps_of(st.stop_ms, m.dt_ms);
        if (st.k == stimulus_spec::kind::pulse_train || st.k == stimulus_spec::kind::probability_pulses) {
            s.width_steps = std::max<std::uint64_t>(1, steps_of(st.width_ms, m.dt_ms));
            s.period_steps = std::max<std::uint64_t>(s.width_steps, steps_of(st.period_ms, m.dt_ms));
        }
        s.probabilistic = st.k == stimulus_spec::kind::probability_pulses;
        if (st.k == stimulus_spec::kind::sine) {
            s.wave = stimulus::waveform::sine;
            s.offset_pA = st.offset_nA * 1000;
            s.radians_per_step = 2 * std::numbers::pi * st.frequency_hz * m.dt_ms / 1000;
            s.phase_rad = st.phase_deg * std::numbers::pi / 180;
        } else if (st.k == stimulus_spec::kind::noise) {
            s.wave = stimulus::waveform::noise;
            s.amplitude_pA = st.mean_nA * 1000;
            s.stdev_pA = st.stdev_nA * 1000;
            s.draw_steps = std::max<std::uint64_t>(1, steps_of(st.interval_ms, m.dt_ms));
        }
        if (pop.ensemble && st.k != stimulus_spec::kind::value)
            throw input_error(st.loc, fmt::format("'{}' is an ensemble, whose input current is unitless", st.target),
                              "a stimulus of kind value");
        if (st.k == stimulus_spec::kind::value) {
            if (!pop.ensemble)
                throw input_error(st.target_loc, fmt::format("a value stimulus feeds an ensemble; '{}' is a population", st.target),
                                  "an ensemble declared under `ensembles:`");
            if (st.first != 0 || count != pop.size)
                throw input_error(st.loc, "a value stimulus feeds the whole ensemble", "no `first` or `count`");
            s.initial_value = st.value.empty() ? std::vector<double>(pop.ensemble->dimensions, 0.0) : st.value;
            if (s.initial_value.size() != pop.ensemble->dimensions)
                throw input_error(st.loc, fmt::format("{} values for an ensemble of {} dimensions", st.value.size(), pop.ensemble->dimensions),
                                  fmt::format("`value:` with {} numbers", pop.ensemble->dimensions));
        }
        s.initial_probability = st.probability;
        s.rng_key = core::stream_key(m.seed, "stimulus." + st.name);
        pop.stimulated = true;
        m.stimuli.push_back(s);
    }
}

void build_record(const brain_spec& spec, brain_model& m) {
    const auto& rec = spec.record;
    if (!rec.spike_populations.empty()) {
        for (auto& p : m.populations) p.recorded = false;
        for (std::size_t i = 0; i < rec.spike_populations.size(); ++i)
            m.populations[require_population(m, rec.spike_populations[i], rec.spike_locs[i])].recorded = true;
    }
    m.trace_interval = core::ticks_from_ms(rec.trace_interval_ms, rec.loc, "trace_interval_ms");
    for (const auto& t : rec.traces) {
        if (!t.projection.empty()) continue;  // build_synapse_probes
        const std::size_t pi = require_population(m, t.population, t.loc);
        const auto& pop = m.populations[pi];
        const auto& vars = pop.model->state_names();
        const auto& currents = pop.model->current_names();
        int var = -1, current = -1;
        if (auto it = std::find(vars.begin(), vars.end(), t.variable); it != vars.end()) {
            var = static_cast<int>(it - vars.begin());
        } else if (auto c = std::find(currents.begin(), currents.end(), t.variable); c != currents.end()) {
            current = static_cast<int>(c - currents.begin());
        } else if (auto r = std::find(pop.receptors.names.begin(), pop.receptors.names.end(),
                                      t.variable.rfind("g_", 0) == 0 ? t.variable.substr(2) : "");
                   r != pop.receptors.names.end()) {
            var = -1 - static_cast<int>(r - pop.receptors.names.begin());
        } else {
            std::vector<std::string> known = vars;
            for (const auto& r2 : pop.receptors.names) known.push_back("g_" + r2);
            known.insert(known.end(), currents.begin(), currents.end());
            throw input_error(t.loc, fmt::format("population '{}' has no variable '{}'{}", t.population, t.variable, core::did_you_mean(t.variable, known)),
                              "one of " + core::one_of(known));
        }
        for (std::size_t n : t.neurons) {
            if (n >= pop.size)
                throw input_error(t.loc, fmt::format("neuron {} outside population '{}' of {}", n, t.population, pop.size),
                                  fmt::format("an index below {}", pop.size));
            m.probes.push_back({fmt::format("brain.{}[{}].{}", t.population, n, t.variable), pi, n, var, current});
        }
    }
}

}  // namespace

brain_model build_brain(const brain_spec& spec, std::uint64_t seed, const rank_layout& ranks) {
    const auto t0 = std::chrono::steady_clock::now();
    brain_model m;
    m.file = spec.file;
    m.seed = seed;
    m.dt_ms = spec.dt_ms;
    m.dt_ticks = core::ticks_from_ms(spec.dt_ms, spec.dt_loc, "dt_ms");
    for (const auto& c : spec.channels) {
        for (const auto& other : m.channels)
            if (other->name == c.name) throw input_error(c.loc, fmt::format("channel '{}' is declared twice", c.name), "unique channel names");
        m.channels.push_back(compile_channel(c));
    }
    double memory = 0;
    const expanded_spec x = expand_ensembles(spec, seed, memory);
    const brain_spec built = scaled(x.spec);
    if (ranks.size > 1) check_ranks(built);
    check_memory(built, memory, ranks, check_delays(built));
    build_populations(built, m, x.ensembles);
    cut_ranks(m, ranks);
    check_projections(built, m);
    if (m.n_neurons >= UINT32_MAX || m.n_inputs >= UINT32_MAX)
        throw input_error({spec.file}, fmt::format("{} neurons are more than one brain can index", m.n_neurons), "fewer than 2^32");
    const synapse_origin origin = connect(built, m);
    build_stimuli(built, m);
    build_record(built, m);
    build_synapse_probes(built, m, origin);
    if (built.record.connections) m.synapse_projection = origin.projection;
    build_decoded(built, m);
    m.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m.resident_bytes_per_synapse = synapse_bytes(m);
    return m;
}

}  // namespace neuroloop::brain
