// The brain step. Each worker owns one partition (a range of global neurons and so a range of the
// synaptic input space). Per brain step:
//   1. stimuli set i_ext of the partition's stimulated neurons
//   2. each population block is advanced; spikes go to the partition's buffer for this parity
//   3. barrier: every partition's spikes of this step are now final
//   4. each worker walks all partitions' spikes in partition order (= ascending global index) and
//      adds their weights into the ring slots of its own targets only
// Nobody writes another partition's data, so no locks are needed, and each target sums its inputs
// in the same order for any number of workers: results are identical for 1 or N threads. On several
// ranks (rank_exchange.hpp) worker 0 fills the other ranks' ghost partitions between 3 and 4, and
// the workers meet once more before delivering: the same order again, for any rank count.
// A buffer of parity p is rewritten two steps later, after everyone has passed the barrier of the
// step in between, i.e. after everyone has finished reading it.
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "neuroloop/brain/brain.hpp"
#include "neuroloop/brain/nef.hpp"
#include "neuroloop/brain/rank_exchange.hpp"
#include "neuroloop/core/assert.hpp"
#include "neuroloop/core/rng.hpp"
#include "nef_build.hpp"
#include "short_term.hpp"
#include "stdp.hpp"

namespace neuroloop::brain {

namespace {

void apply_stimuli(const brain_model& m, brain_state& s, const partition& part, std::uint64_t step) {
    for (std::size_t p = 0; p < m.populations.size(); ++p) {
        const auto& pop = m.populations[p];
        if (!pop.stimulated) continue;
        const std::size_t lo = std::max(part.begin, pop.first), hi = std::min(part.end, pop.first + pop.size);
        if (lo >= hi) continue;
        auto& i_ext = s.populations[p].i_ext;
        std::fill(i_ext.begin() + (lo - pop.first), i_ext.begin() + (hi - pop.first), 0.0);
        for (std::size_t k = 0; k < m.stimuli.size(); ++k) {
            const auto& st = m.stimuli[k];
            if (st.population != p || !st.within(step)) continue;
            const std::size_t a = std::max(lo, pop.first + st.first), b = std::min(hi, pop.first + st.first + st.count);
            if (!st.initial_value.empty()) {  // an ensemble's value input, encoded: gain_j e_j · x / radius
                const auto& enc = pop.ensemble->scaled_encoders;
                const auto& x = s.stimulus_value[k];
                for (std::size_t g = a; g < b; ++g) {
                    const auto j = static_cast<Eigen::Index>(g - pop.first);
                    double sum = 0;
                    for (std::size_t d = 0; d < x.size(); ++d) sum += enc(j, static_cast<Eigen::Index>(d)) * x[d];
                    i_ext[g - pop.first] += sum;
                }
                continue;
            }
            if (!st.probabilistic) {
                if (st.active(step)) {
                    const double current = st.current_pA(step);
                    for (std::size_t g = a; g < b; ++g) i_ext[g - pop.first] += current;
                }
                continue;
            }
            // a draw per neuron every period, counter-based so any partition draws the same
            const bool draw = (step - st.start_step) % st.period_steps == 0;
            const double* prob = s.stimulus_probability[k].data();
            std::uint64_t* end = s.pulse_end[k].data();
            for (std::size_t g = a; g < b; ++g) {
                const std::size_t j = g - pop.first - st.first;
                if (draw && core::counter_uniform(st.rng_key, j, step) < prob[j]) end[j] = step + st.width_steps;
                if (step < end[j]) i_ext[g - pop.first] += st.amplitude_pA;
            }
        }
    }
}

void advance_neurons(const brain_model& m, brain_state& s, partition& part, std::uint64_t step) {
    const int parity = static_cast<int>(step & 1);
    std::size_t n_fired = 0;
    const std::size_t slot = static_cast<std::size_t>(step % s.ring_slots);
    for (std::size_t p = 0; p < m.populations.size(); ++p) {
        const auto& pop = m.populations[p];
        const std::size_t lo = std::max(part.begin, pop.first), hi = std::min(part.end, pop.first + pop.size);
        if (lo >= hi) continue;
        auto& ps = s.populations[p];
        double* cols[max_state_columns];
        for (std::size_t v = 0; v < ps.vars.size(); ++v) cols[v] = ps.vars[v].data();
        neuron_block b;
        b.begin = lo - pop.first;
        b.end = hi - pop.first;
        b.vars = cols;
        b.g = ps.g.data();
        b.g_aux = ps.g_aux.data();
        b.input = s.ring.data() + slot * m.n_inputs + pop.input_base;
        b.i_ext = ps.i_ext.data();
        b.refractory = ps.refractory.data();
        b.step = step;
        b.fired = part.scratch.data();
        pop.model->advance(b);
        for (std::size_t k = 0; k < b.n_fired; ++k) {
            const auto g = static_cast<std::uint32_t>(pop.first + b.fired[k]);
            part.fired[parity][n_fired++] = g;
            short_term_spike(m, s, g, step);
            if (!m.stdp.empty()) stdp_spike(m, s, g, step);
            part.log[part.n_log++] = {step, g};
        }
    }
    part.n_fired[parity] = n_fired;
}

void deliver(const brain_model& m, brain_state& s, partition& part, std::uint64_t step) {
    const int parity = static_cast<int>(step & 1);
    const auto& syn = m.synapses;
    const std::size_t cuts = s.n_local - 1, own = static_cast<std::size_t>(&part - s.partitions.data()) - s.first_local;
    const std::uint32_t* split = s.split.data();
    const std::size_t slots = s.ring_slots;
    double* ring = s.ring.data();
    const std::size_t n_inputs = m.n_inputs;
    const std::size_t now = static_cast<std::size_t>(step % slots);
    std::uint64_t events = 0;
    for (const auto& src : s.partitions) {
        for (std::size_t k = 0; k < src.n_fired[parity]; ++k) {
            const std::uint32_t pre = src.fired[parity][k];
            for (std::uint64_t seg = syn.row[pre]; seg < syn.row[pre + 1]; ++seg) {
                const std::uint32_t* seg_first = syn.target.data() + syn.segment[seg];
                const std::uint32_t* a = own == 0 ? seg_first : seg_first + split[seg * cuts + own - 1];
                const std::uint32_t* b = own == cuts ? syn.target.data() + syn.segment[seg + 1] : seg_first + split[seg * cuts + own];
                // delays are below `slots`, so one conditional subtraction replaces a division
                std::size_t sl = now + syn.segment_delay[seg];
                sl -= sl >= slots ? slots : 0;
                double* slot = ring + sl * n_inputs;
                const std::size_t first = static_cast<std::size_t>(a - syn.target.data());
                const std::int64_t stp = syn.segment_stp[seg];
                const std::int32_t rule = m.stdp.segment_rule[seg];
                if (rule >= 0) {
                    float* w = s.weights.data() + first;  // STDP changes them in the state
                    const auto& p = m.stdp.rules[static_cast<std::size_t>(rule)];
                    const double efficacy = stp < 0 ? 1.0 : s.stp_efficacy[parity][static_cast<std::size_t>(stp)];
                    for (const std::uint32_t* t = a; t != b; ++t, ++w) {
                        slot[*t] += *w * efficacy;  // delivered at the weight before this spike's depression
                        const double y = stdp_trace(m, s, s.trace_post, p.decay_minus_per_step, static_cast<std::size_t>(rule), m.stdp.input_neuron[*t], step);
                        stdp_change(p, s, static_cast<std::size_t>(w - s.weights.data()), stdp_depression(p, *w, y), step);
                    }
                } else if (const float release = syn.segment_release[seg]; release < 1) {
                    // each synapse of the segment draws its own crossing, keyed by (synapse, step)
                    const float* w = syn.weight.data() + first;
                    const double efficacy = stp < 0 ? 1.0 : s.stp_efficacy[parity][static_cast<std::size_t>(stp)];
                    for (const std::uint32_t* t = a; t != b; ++t, ++w)
                        if (core::counter_uniform(syn.release_key, static_cast<std::uint64_t>(w - syn.weight.data()), step) < release) slot[*t] += *w * efficacy;
                } else if (stp < 0) {
                    const float* w = syn.weight.data() + first;  // static: the model's weights
                    for (const std::uint32_t* t = a; t != b; ++t, ++w) slot[*t] += *w;
                } else {
                    const float* w = syn.weight.data() + first;
                    const double efficacy = s.stp_efficacy[parity][static_cast<std::size_t>(stp)];
                    for (const std::uint32_t* t = a; t != b; ++t, ++w) slot[*t] += *w * efficacy;
                }
                events += static_cast<std::uint64_t>(b - a);
            }
        }
    }
    part.events += events;
    if (m.stdp.empty()) return;
    for (std::size_t k = 0; k < part.n_fired[parity]; ++k) stdp_potentiate(m, s, part.fired[parity][k], step);
}

// true when no value is inf or NaN (exponent bits all ones): an integer OR-reduction that
// vectorises, so the per-step check costs a fraction of the neuron update
bool all_finite(const double* x, std::size_t n) {
    std::uint64_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) bad |= (std::bit_cast<std::uint64_t>(x[i]) & 0x7ff0000000000000ULL) == 0x7ff0000000000000ULL;
    return bad == 0;
}

void check_partition(const brain_model& m, const brain_state& s, partition& part) {
    for (std::size_t p = 0; p < m.populations.size() && part.bad_neuron < 0; ++p) {
        const auto& pop = m.populations[p];
        const std::size_t lo = std::max(part.begin, pop.first), hi = std::min(part.end, pop.first + pop.size);
        if (lo >= hi) continue;
        for (const auto& col : s.populations[p].vars) {
            if (all_finite(col.data() + (lo - pop.first), hi - lo)) continue;
            for (std::size_t g = lo; g < hi; ++g)
                if (!std::isfinite(col[g - pop.first])) {
                    part.bad_neuron = static_cast<std::int64_t>(g);
                    return;
                }
        }
    }
}

}  // namespace

void advance(const brain_model& m, brain_state& s, core::thread_team& team, std::uint64_t n_steps) {
#ifdef NEUROLOOP_BENCH_SLOWDOWN
    // a test build only: the advance waits half as long again as it took, so that the benchmark
    // harness can be shown to flag a slower brain step (CMake option NEUROLOOP_BENCH_SLOWDOWN)
    const auto slowdown_start = std::chrono::steady_clock::now();
    struct slowdown {
        std::chrono::steady_clock::time_point start;
        ~slowdown() {
            const auto end = std::chrono::steady_clock::now();
            while (std::chrono::steady_clock::now() - end < (end - start) / 2) {}
        }
    } const slowdown_hook{slowdown_start};
#endif
    NEUROLOOP_ASSERT(s.n_local == team.size());
    NEUROLOOP_ASSERT(n_steps <= s.max_steps_per_advance);
    const std::uint64_t first = s.step;
    for (auto& ghost : s.partitions) ghost.n_log = ghost.log_cursor = 0;
    team.run([&](std::size_t w) {
        partition& part = s.partitions[s.first_local + w];
        for (std::uint64_t step = first; step < first + n_steps; ++step) {
            apply_stimuli(m, s, part, step);
            advance_neurons(m, s, part, step);
            team.sync();
            if (s.exchange) {
                if (w == 0) exchange_spikes(s, step);
                team.sync();
            }
            deliver(m, s, part, step);
            // with STDP, traces written in the next neuron phase are read during this delivery
            if (!m.stdp.empty()) team.sync();
        }
        check_partition(m, s, part);
    });
    if (!m.decoded.empty()) update_decoded(m, s, first, n_steps);
    s.step = first + n_steps;
}

void check_finite(const brain_model& m, const brain_state& s) {
    for (const auto& part : s.partitions) {
        if (part.bad_neuron < 0) continue;
        const auto g = static_cast<std::size_t>(part.bad_neuron);
        const auto& pop = m.populations[m.population_of(g)];
        throw core::numerical_error(fmt::format("neuron {}[{}]", pop.name, g - pop.first),
                                    static_cast<double>(s.step) * m.dt_ms, "state is no longer finite");
    }
}

double read_probe(const brain_model& m, const brain_state& s, const trace_probe& p) {
    const auto& ps = s.populations[p.population];
    if (p.current >= 0) {
        const double* vars[max_state_columns];
        for (std::size_t c = 0; c < ps.vars.size(); ++c) vars[c] = ps.vars[c].data();
        return m.populations[p.population].model->current(static_cast<std::size_t>(p.current), vars, p.neuron);
    }
    if (p.variable >= 0) return ps.vars[static_cast<std::size_t>(p.variable)][p.neuron];
    const std::size_t nr = m.populations[p.population].receptors.size();
    return ps.g[p.neuron * nr + static_cast<std::size_t>(-1 - p.variable)];
}

std::vector<double>* find_column(const brain_model& m, brain_state& s, std::size_t population, const std::string& variable) {
    const auto& names = m.populations[population].model->state_names();
    const auto it = std::find(names.begin(), names.end(), variable);
    return it == names.end() ? nullptr : &s.populations[population].vars[static_cast<std::size_t>(it - names.begin())];
}

}  // namespace neuroloop::brain
