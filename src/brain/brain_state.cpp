#include "neuroloop/brain/brain_state.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "draw.hpp"
#include "neuroloop/brain/rank_exchange.hpp"
#include "neuroloop/core/assert.hpp"

namespace neuroloop::brain {

namespace {

population_state initial_state(const brain_model& m, const population& pop) {
    population_state ps;
    const auto& names = pop.model->state_names();
    const auto defaults = pop.model->default_state();
    const std::size_t nr = pop.receptors.size();
    ps.vars.resize(names.size());
    for (std::size_t v = 0; v < names.size(); ++v) ps.vars[v].assign(pop.size, defaults[v]);
    ps.g.assign(pop.size * nr, 0.0);
    ps.g_aux.assign(pop.size * nr, 0.0);
    ps.i_ext.assign(pop.size, 0.0);
    ps.refractory.assign(pop.size, 0);
    // one stream per (population, variable), drawn neuron by neuron
    for (const auto& [var, dist] : pop.init) {
        const auto it = std::find(names.begin(), names.end(), var);
        if (it != names.end()) {
            core::rng_stream rng(m.seed, "init." + pop.name + "." + var);
            for (auto& x : ps.vars[static_cast<std::size_t>(it - names.begin())]) x = draw(dist, rng);
            continue;
        }
        // g_<receptor>, or g for every receptor; negative draws kept, as in the published benchmark
        for (std::size_t r = 0; r < nr; ++r) {
            if (var != "g" && var != "g_" + pop.receptors.names[r]) continue;
            core::rng_stream rng(m.seed, "init." + pop.name + ".g_" + pop.receptors.names[r]);
            for (std::size_t i = 0; i < pop.size; ++i) ps.g[i * nr + r] = draw(dist, rng);
        }
    }
    return ps;
}

}  // namespace

brain_state::brain_state(const brain_model& m, std::size_t n_partitions, std::size_t steps_per_advance) {
    for (const auto& pop : m.populations) populations.push_back(initial_state(m, pop));
    ring_slots = static_cast<std::size_t>(m.max_delay_steps) + 1;
    ring.assign(ring_slots * m.n_inputs, 0.0);

    for (const auto& st : m.stimuli) {
        stimulus_probability.emplace_back(st.probabilistic ? st.count : 0, st.initial_probability);
        pulse_end.emplace_back(st.probabilistic ? st.count : 0, 0);
        stimulus_value.push_back(st.initial_value);
    }
    for (const auto& d : m.decoded) decoded.emplace_back(d.dimensions, 0.0);
    if (!m.stdp.empty()) weights = m.synapses.weight;
    trace_pre.assign(m.stdp.rules.size() * m.n_neurons, 0.0);
    trace_post.assign(m.stdp.rules.size() * m.n_neurons, 0.0);
    trace_step.assign(m.stdp.rules.size() * m.n_neurons, -1);
    if (m.stdp.any_reward_modulated()) {
        eligibility.assign(m.synapses.size(), 0.0);
        eligibility_step.assign(m.synapses.size(), 0);
    }
    const std::size_t n_stp = m.short_term.size();
    stp_u.assign(n_stp, 0.0);
    stp_r.assign(n_stp, 1.0);
    stp_a.assign(n_stp, 1.0);
    stp_efficacy[0].assign(n_stp, 1.0);
    stp_efficacy[1].assign(n_stp, 1.0);
    stp_last_step.assign(n_stp, -1);

    max_steps_per_advance = std::max<std::size_t>(1, steps_per_advance);
    // this rank's neurons in n_local equal cuts, each other rank's in one ghost partition
    n_local = std::max<std::size_t>(1, n_partitions);
    const auto own = static_cast<std::size_t>(m.rank);
    first_local = own;
    const std::size_t lo = m.rank_first[own], hi = m.rank_first[own + 1];
    for (std::size_t r = 0; r < m.n_ranks(); ++r) {
        if (r != own) {
            partitions.emplace_back().begin = m.rank_first[r];
            partitions.back().end = m.rank_first[r + 1];
            continue;
        }
        for (std::size_t k = 0; k < n_local; ++k) {
            partitions.emplace_back().begin = lo + (hi - lo) * k / n_local;
            partitions.back().end = lo + (hi - lo) * (k + 1) / n_local;
        }
    }
    for (auto& part : partitions) {
        const std::size_t size = part.end - part.begin;
        part.fired[0].assign(size, 0);
        part.fired[1].assign(size, 0);
        part.scratch.assign(size, 0);
        part.log.resize(size * max_steps_per_advance);
    }

    const auto& syn = m.synapses;
    const std::size_t n_segments = syn.segment_delay.size(), cuts = n_local - 1;
    const auto local_input = [&](std::size_t k) {
        return static_cast<std::uint32_t>(m.input_of(k < n_local ? partitions[first_local + k].begin : partitions[first_local + n_local - 1].end));
    };
    split.resize(n_segments * cuts);
    for (std::size_t seg = 0; seg < n_segments; ++seg) {
        const std::uint32_t* t0 = syn.target.data() + syn.segment[seg];
        const std::uint32_t* t1 = syn.target.data() + syn.segment[seg + 1];
        NEUROLOOP_ASSERT(t0 == t1 || (*t0 >= local_input(0) && *(t1 - 1) < local_input(n_local)));
        for (std::size_t k = 1; k < n_local; ++k)
            split[seg * cuts + k - 1] = static_cast<std::uint32_t>(std::lower_bound(t0, t1, local_input(k)) - t0);
    }
    if (m.n_ranks() > 1) exchange = make_rank_exchange(m, *this);
}

}  // namespace neuroloop::brain

namespace neuroloop::brain {

namespace {

template <class T>
void copy_same(std::vector<T>& to, const std::vector<T>& from, const char* what) {
    if (to.size() != from.size()) throw std::invalid_argument(fmt::format("{}: {} values, the rebuilt brain has {}", what, from.size(), to.size()));
    to = from;
}

}  // namespace

void adopt_dynamics(brain_state& to, const brain_state& from) {
    if (to.populations.size() != from.populations.size() || to.partitions.size() != from.partitions.size())
        throw std::invalid_argument("the rebuilt brain has other populations or partitions");
    for (std::size_t k = 0; k < to.populations.size(); ++k) {
        auto& a = to.populations[k];
        const auto& b = from.populations[k];
        if (a.vars.size() != b.vars.size()) throw std::invalid_argument("a population's model has other state variables");
        for (std::size_t c = 0; c < a.vars.size(); ++c) copy_same(a.vars[c], b.vars[c], "a state variable");
        copy_same(a.g, b.g, "synaptic conductances");
        copy_same(a.g_aux, b.g_aux, "synaptic conductances");
        copy_same(a.refractory, b.refractory, "refractory counts");
    }
    // input in flight keeps its arrival step: slot = step mod ring_slots on either side
    const std::size_t n_inputs = from.ring.size() / from.ring_slots;
    if (to.ring.size() / to.ring_slots != n_inputs) throw std::invalid_argument("the rebuilt brain has other synaptic inputs");
    std::fill(to.ring.begin(), to.ring.end(), 0.0);
    for (std::size_t d = 0; d < std::min(to.ring_slots, from.ring_slots); ++d) {
        const std::size_t a = (from.step + d) % to.ring_slots, b = (from.step + d) % from.ring_slots;
        std::copy_n(from.ring.begin() + static_cast<std::ptrdiff_t>(b * n_inputs), n_inputs, to.ring.begin() + static_cast<std::ptrdiff_t>(a * n_inputs));
    }
    for (std::size_t k = 0; k < to.partitions.size(); ++k)
        for (int parity = 0; parity < 2; ++parity) {
            to.partitions[k].fired[parity] = from.partitions[k].fired[parity];
            to.partitions[k].n_fired[parity] = from.partitions[k].n_fired[parity];
        }
    copy_same(to.stp_u, from.stp_u, "short-term plasticity");
    copy_same(to.stp_r, from.stp_r, "short-term plasticity");
    copy_same(to.stp_a, from.stp_a, "short-term plasticity");
    copy_same(to.stp_last_step, from.stp_last_step, "short-term plasticity");
    for (int parity = 0; parity < 2; ++parity) copy_same(to.stp_efficacy[parity], from.stp_efficacy[parity], "short-term plasticity");
    // weights are the rebuilt model's: it was built from the weights as they are now
    copy_same(to.trace_pre, from.trace_pre, "STDP traces");
    copy_same(to.trace_post, from.trace_post, "STDP traces");
    copy_same(to.trace_step, from.trace_step, "STDP traces");
    copy_same(to.eligibility, from.eligibility, "eligibility");
    copy_same(to.eligibility_step, from.eligibility_step, "eligibility");
    to.decoded = from.decoded.size() == to.decoded.size() ? from.decoded : to.decoded;
    to.step = from.step;
}

}  // namespace neuroloop::brain
