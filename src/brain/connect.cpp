#include "connect.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <tuple>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "draw.hpp"
#include "neuroloop/core/interrupt.hpp"
#include "neuroloop/core/thread_team.hpp"

namespace neuroloop::brain {

namespace {

std::int32_t add_stdp_rule(stdp_table& t, const stdp_spec& s, double dt) {
    t.rules.push_back({s.multiplicative, s.reward_modulated, s.a_plus, s.a_minus, std::exp(-dt / s.tau_plus_ms),
                       std::exp(-dt / s.tau_minus_ms), s.w_min, s.w_max, std::exp(-dt / s.tau_elig_ms), s.learning_rate});
    return static_cast<std::int32_t>(t.rules.size() - 1);
}

// one slot per (plastic projection, presynaptic neuron)
std::int64_t add_stp_slots(short_term_table& t, const short_term_spec& s, std::size_t n_pre) {
    const auto base = static_cast<std::int64_t>(t.slot_projection.size());
    t.projections.push_back({s.U, s.tau_rec_ms, s.tau_facil_ms, s.aug_delta, s.tau_aug_ms});
    t.slot_projection.insert(t.slot_projection.end(), n_pre, static_cast<std::uint32_t>(t.projections.size() - 1));
    return base;
}


// the (pre i, post j) pairs of a projection; order does not matter, connect() sorts
template <class Emit>
void for_each_pair(const projection_spec& p, const population& pre, const population& post, bool same,
                   core::rng_stream& rng, Emit emit) {
    const std::size_t n_pre = pre.size, n_post = post.size;
    const auto allowed = [&](std::size_t i, std::size_t j) { return p.allow_self || !same || i != j; };
    switch (p.rule) {
        case connect_rule::all_to_all:
            for (std::size_t i = 0; i < n_pre; ++i)
                for (std::size_t j = 0; j < n_post; ++j)
                    if (allowed(i, j)) emit(i, j);
            break;
        case connect_rule::one_to_one:
            for (std::size_t i = 0; i < n_pre; ++i) emit(i, i);
            break;
        case connect_rule::fixed_probability: {
            if (p.probability <= 0) break;
            // geometric skips: one draw per synapse instead of one per pair
            const double log_q = std::log1p(-std::min(p.probability, 1.0 - 1e-16));
            for (std::size_t i = 0; i < n_pre; ++i)
                for (std::size_t j = 0;; ++j) {
                    if (p.probability < 1) j += static_cast<std::size_t>(std::log(1.0 - rng.uniform()) / log_q);
                    if (j >= n_post) break;
                    if (allowed(i, j)) emit(i, j);
                }
            break;
        }
        case connect_rule::fixed_indegree: {
            // Floyd's sampling: `indegree` distinct partners per target, each subset equally likely
            const std::size_t pool = same && !p.allow_self ? n_pre - 1 : n_pre;
            std::vector<std::size_t> chosen;
            for (std::size_t j = 0; j < n_post; ++j) {
                chosen.clear();
                for (std::size_t t = pool - p.indegree; t < pool; ++t) {
                    const std::size_t r = static_cast<std::size_t>(rng.below(t + 1));
                    chosen.push_back(std::find(chosen.begin(), chosen.end(), r) == chosen.end() ? r : t);
                }
                for (std::size_t c : chosen) emit(same && !p.allow_self && c >= j ? c + 1 : c, j);  // skip j itself
            }
            break;
        }
        case connect_rule::fixed_total_number: {
            // each synapse an independent uniform pair, so in-degrees are binomial and pairs may
            // repeat, as NEST's fixed_total_number with multapses
            const std::size_t pool = same && !p.allow_self ? n_pre - 1 : n_pre;
            for (std::size_t k = 0; k < p.n_synapses; ++k) {
                const auto j = static_cast<std::size_t>(rng.below(n_post));
                const auto c = static_cast<std::size_t>(rng.below(pool));
                emit(same && !p.allow_self && c >= j ? c + 1 : c, j);
            }
            break;
        }
        case connect_rule::distance_dependent:
            for (std::size_t i = 0; i < n_pre; ++i)
                for (std::size_t j = 0; j < n_post; ++j) {
                    if (!allowed(i, j)) continue;
                    const auto& a = pre.position[i];
                    const auto& b = post.position[j];
                    const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
                    if (d > p.max_distance_um) continue;
                    const double fall = p.gaussian ? std::exp(-d * d / (2 * p.sigma_um * p.sigma_um)) : std::exp(-d / p.sigma_um);
                    if (rng.uniform() < p.probability * fall) emit(i, j);
                }
            break;
        case connect_rule::explicit_list:
            for (const auto& [i, j] : p.pairs) emit(i, j);
            break;
    }
}

void check_rule(const projection_spec& p, const population& pre, const population& post) {
    if (p.rule == connect_rule::one_to_one && pre.size != post.size)
        throw core::input_error(p.loc, fmt::format("one_to_one needs equal sizes ('{}' has {}, '{}' has {})", p.pre, pre.size, p.post, post.size),
                                "populations of the same size");
    const std::size_t pool = p.pre == p.post && !p.allow_self ? pre.size - 1 : pre.size;
    if (p.rule == connect_rule::fixed_total_number && p.n_synapses > 0 && pool == 0)
        throw core::input_error(p.loc, fmt::format("'{}' of one neuron has no partner but itself", p.pre), "allow_self: true or a larger population");
    if (p.rule == connect_rule::fixed_indegree && p.indegree > pool)
        throw core::input_error(p.loc, fmt::format("indegree {} exceeds the {} possible partners in '{}'", p.indegree, pool, p.pre),
                                fmt::format("indegree <= {}", pool));
    for (const auto& [i, j] : p.pairs)
        if (i >= pre.size || j >= post.size)
            throw core::input_error(p.loc, fmt::format("pair [{}, {}] outside '{}' ({}) → '{}' ({})", i, j, p.pre, pre.size, p.post, post.size),
                                    "indices below the population sizes");
}

// runs job(k) for every k in [0, n) on the cores this process may use; each job writes only what k owns, so
// the result does not depend on the number of cores. The first exception is rethrown.
template <class Job>
void parallel_for(std::size_t n, Job job) {
    const std::size_t workers = std::min(n, core::usable_cores());
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_mutex;
    const auto work = [&] {
        for (std::size_t k; (k = next++) < n;) {
            try {
                job(k);
            } catch (...) {
                const std::lock_guard lock(error_mutex);
                if (!error) error = std::current_exception();
                next = n;
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

// one projection, resolved against the built populations
struct plan {
    const projection_spec* spec;
    const population *pre, *post;
    std::size_t receptor;
    std::int64_t stp_base;   ///< first short-term slot, or −1
    std::int32_t stdp_rule;  ///< or −1
    std::vector<std::uint64_t> cursor;  ///< per presynaptic neuron: its synapses counted, then where the next one goes
    std::uint16_t max_delay = 1;  ///< over its synapses kept on this rank
    std::int64_t stp_slot(std::size_t g) const { return stp_base < 0 ? -1 : stp_base + static_cast<std::int64_t>(g - pre->first); }
};

// draws the projection's synapses, handing each kept one to keep(i, j, weight, delay); both
// passes of connect() replay the same stream of pairs. A synapse's weight and delay are values
// of counter-based streams keyed by its place in that stream, so the first pass, which only
// counts, and a rank, for the synapses onto other ranks' neurons, need not draw them.
template <bool Values, class Keep>
void draw_synapses(plan& pl, const brain_model& m, Keep keep) {
    const auto& p = *pl.spec;
    core::rng_stream rng(m.seed, "projection." + p.name);
    const std::uint64_t weight_key = core::stream_key(m.seed, "projection." + p.name + ".weight");
    const std::uint64_t delay_key = core::stream_key(m.seed, "projection." + p.name + ".delay");
    const std::size_t own_first = m.rank_first[static_cast<std::size_t>(m.rank)], own_end = m.rank_first[static_cast<std::size_t>(m.rank) + 1];
    // a projection onto no neuron of this rank is not drawn here at all (its stream is its own,
    // so the others' draws stay the same; the delay ring need only cover this rank's delays)
    if (pl.post->first + pl.post->size <= own_first || pl.post->first >= own_end) return;
    std::uint64_t drawn = 0;
    for_each_pair(p, *pl.pre, *pl.post, p.pre == p.post, rng, [&](std::size_t i, std::size_t j) {
        const std::uint64_t k = drawn++;
        if ((drawn & 0xFFFF) == 0) core::throw_if_interrupted();  // Ctrl-C during a long build
        // on several ranks every rank draws every pair, from the same streams, and keeps those onto
        // its own neurons: the network is the same for any rank count
        if (pl.post->first + j < own_first || pl.post->first + j >= own_end) return;
        if constexpr (!Values) {
            keep(i, j, 0.0f, std::uint16_t{0});
        } else {
            const double raw = !p.pair_weight.empty()    ? p.pair_weight[k]
                               : p.weight_matrix.empty() ? draw_at(p.weight, weight_key, k)
                                                         : p.weight_matrix[i * pl.post->size + j];
            const double w = p.weight_in_pA ? raw : std::max(0.0, raw);  // a conductance cannot be negative
            const double delay_ms = p.pair_delay_ms.empty() ? draw_at(p.delay_ms, delay_key, k) : p.pair_delay_ms[k];
            const auto d = static_cast<std::uint16_t>(std::clamp(std::round(delay_ms / m.dt_ms), 1.0, 65535.0));
            pl.max_delay = std::max(pl.max_delay, d);
            keep(i, j, static_cast<float>(w), d);
        }
    });
}

// within each row, the order delivery needs: by short-term slot, STDP rule, delay, then target,
// ties in the order drawn (projection, then draw), so the table is what a stable sort would give.
// Within a row a projection's slot is its first slot plus the row's offset, so ranking the
// projections by (first slot, rule) once lets one 64-bit key per synapse carry the whole order.
void sort_rows(brain_model& m, const std::vector<plan>& plans, std::vector<std::uint16_t>& delay, std::vector<std::uint16_t>& proj) {
    std::vector<std::uint16_t> rank(plans.size());
    {
        std::vector<std::size_t> by(plans.size());
        std::iota(by.begin(), by.end(), 0);
        const auto group = [&](std::size_t k) { return std::tuple{plans[k].stp_base, plans[k].stdp_rule, plans[k].spec->release_probability}; };
        std::stable_sort(by.begin(), by.end(), [&](std::size_t a, std::size_t b) { return group(a) < group(b); });
        for (std::size_t i = 0, r = 0; i < by.size(); ++i) {
            if (i > 0 && group(by[i]) != group(by[i - 1])) ++r;
            rank[by[i]] = static_cast<std::uint16_t>(r);
        }
    }
    auto& s = m.synapses;
    constexpr std::size_t chunks = 64;
    parallel_for(chunks, [&](std::size_t c) {
        std::vector<std::pair<std::uint64_t, std::uint32_t>> order;  // (key, place drawn)
        std::vector<std::uint32_t> target;
        std::vector<float> weight;
        std::vector<std::uint16_t> d, pj;
        for (std::size_t g = m.n_neurons * c / chunks; g < m.n_neurons * (c + 1) / chunks; ++g) {
            const std::uint64_t a = s.row[g], n = s.row[g + 1] - a;
            if (n < 2) continue;
            order.resize(n);
            for (std::uint32_t k = 0; k < n; ++k)
                order[k] = {std::uint64_t{rank[proj[a + k]]} << 48 | std::uint64_t{delay[a + k]} << 32 | s.target[a + k], k};
            std::sort(order.begin(), order.end());
            target.assign(s.target.begin() + a, s.target.begin() + a + n);
            weight.assign(s.weight.begin() + a, s.weight.begin() + a + n);
            d.assign(delay.begin() + a, delay.begin() + a + n);
            pj.assign(proj.begin() + a, proj.begin() + a + n);
            for (std::uint64_t k = 0; k < n; ++k) {
                const std::uint32_t from = order[k].second;
                s.target[a + k] = target[from];
                s.weight[a + k] = weight[from];
                delay[a + k] = d[from];
                proj[a + k] = pj[from];
            }
        }
    });
}

// for every neuron, the plastic synapses ending on it, and the neuron behind each input
void index_plastic_inputs(brain_model& m) {
    auto& t = m.stdp;
    const auto& s = m.synapses;
    t.input_neuron.resize(m.n_inputs);
    for (const auto& pop : m.populations)
        for (std::size_t i = 0; i < pop.size; ++i)
            for (std::size_t r = 0; r < pop.receptors.size(); ++r)
                t.input_neuron[pop.input_base + i * pop.receptors.size() + r] = static_cast<std::uint32_t>(pop.first + i);
    t.in_row.assign(m.n_neurons + 1, 0);
    const auto for_each_plastic = [&](auto f) {
        for (std::size_t g = 0; g < m.n_neurons; ++g)
            for (auto seg = s.row[g]; seg < s.row[g + 1]; ++seg)
                if (t.segment_rule[seg] >= 0)
                    for (auto k = s.segment[seg]; k < s.segment[seg + 1]; ++k) f(g, k, t.segment_rule[seg]);
    };
    if (t.rules.empty()) return;
    for_each_plastic([&](std::size_t, std::uint64_t k, std::int32_t) { ++t.in_row[t.input_neuron[s.target[k]] + 1]; });
    std::partial_sum(t.in_row.begin(), t.in_row.end(), t.in_row.begin());
    t.in_synapse.resize(t.in_row.back());
    t.in_pre.resize(t.in_row.back());
    t.in_rule.resize(t.in_row.back());
    std::vector<std::uint64_t> fill(t.in_row.begin(), t.in_row.end() - 1);
    for_each_plastic([&](std::size_t g, std::uint64_t k, std::int32_t rule) {
        const std::uint64_t at = fill[t.input_neuron[s.target[k]]]++;
        t.in_synapse[at] = k;
        t.in_pre[at] = static_cast<std::uint32_t>(g);
        t.in_rule[at] = static_cast<std::uint32_t>(rule);
    });
}

// the slots each neuron drives, so its spike updates them once, in its own partition
void index_short_term(brain_model& m) {
    auto& t = m.short_term;
    const auto& s = m.synapses;
    t.pre_row.assign(m.n_neurons + 1, 0);
    for (std::size_t g = 0; g < m.n_neurons; ++g) {
        for (auto seg = s.row[g]; seg < s.row[g + 1]; ++seg) {
            const std::int64_t slot = s.segment_stp[seg];
            if (slot >= 0 && (t.pre_slots.size() == t.pre_row[g] || t.pre_slots.back() != static_cast<std::uint64_t>(slot)))
                t.pre_slots.push_back(static_cast<std::uint64_t>(slot));
        }
        t.pre_row[g + 1] = t.pre_slots.size();
    }
}

}  // namespace

// Two passes over each projection's random stream, projections in parallel: the first counts
// each presynaptic neuron's synapses, the second writes them straight into their rows, which are
// then sorted in place. 16 bytes a synapse at the peak, and no per-synapse allocation.
synapse_origin connect(const brain_spec& spec, brain_model& m) {
    synapse_origin origin;
    std::vector<plan> plans;
    for (const auto& p : spec.projections) {
        plan pl{&p, &m.populations[static_cast<std::size_t>(m.find_population(p.pre))], &m.populations[static_cast<std::size_t>(m.find_population(p.post))], 0, -1, -1, {}};
        const auto& names = pl.post->receptors.names;
        pl.receptor = static_cast<std::size_t>(std::find(names.begin(), names.end(), p.receptor) - names.begin());
        check_rule(p, *pl.pre, *pl.post);
        pl.stp_base = p.short_term ? add_stp_slots(m.short_term, *p.short_term, pl.pre->size) : -1;
        pl.stdp_rule = p.stdp ? add_stdp_rule(m.stdp, *p.stdp, m.dt_ms) : -1;
        if (p.stdp && p.release_probability < 1)
            throw core::input_error(p.loc, fmt::format("projection '{}' is plastic and stochastic", p.name),
                                    "release_probability with a static or short-term projection, not with stdp");
        origin.stp_base.push_back(pl.stp_base);
        origin.stdp_rule.push_back(pl.stdp_rule);
        plans.push_back(std::move(pl));
    }
    if (plans.size() > UINT16_MAX)
        throw core::input_error({spec.file}, fmt::format("{} projections", plans.size()), fmt::format("at most {}", UINT16_MAX));

    // pass 1: the synapses of each presynaptic neuron, per projection
    parallel_for(plans.size(), [&](std::size_t k) {
        auto& pl = plans[k];
        pl.cursor.assign(pl.pre->size, 0);
        draw_synapses<false>(pl, m, [&](std::size_t i, std::size_t, float, std::uint16_t) { ++pl.cursor[i]; });
    });
    auto& s = m.synapses;
    s.row.assign(m.n_neurons + 1, 0);
    for (const auto& pl : plans)
        for (std::size_t i = 0; i < pl.pre->size; ++i) s.row[pl.pre->first + i + 1] += pl.cursor[i];
    std::partial_sum(s.row.begin(), s.row.end(), s.row.begin());
    // each projection's place in a row follows the projections before it
    std::vector<std::uint64_t> next(s.row.begin(), s.row.end() - 1);
    for (auto& pl : plans)
        for (std::size_t i = 0; i < pl.pre->size; ++i) {
            const std::uint64_t n = pl.cursor[i];
            pl.cursor[i] = next[pl.pre->first + i];
            next[pl.pre->first + i] += n;
        }

    // pass 2: each synapse into its place
    const std::uint64_t total = s.row.back();
    s.target.resize(total);
    s.weight.resize(total);
    std::vector<std::uint16_t> delay(total), proj(total);
    parallel_for(plans.size(), [&](std::size_t k) {
        auto& pl = plans[k];
        const std::size_t nr = pl.post->receptors.size();
        draw_synapses<true>(pl, m, [&](std::size_t i, std::size_t j, float w, std::uint16_t d) {
            const std::uint64_t at = pl.cursor[i]++;
            s.target[at] = static_cast<std::uint32_t>(pl.post->input_base + j * nr + pl.receptor);
            s.weight[at] = w;
            delay[at] = d;
            proj[at] = static_cast<std::uint16_t>(k);
        });
    });
    sort_rows(m, plans, delay, proj);

    // segments: runs of one delay, short-term slot, STDP rule and release probability within a row
    s.release_key = core::stream_key(m.seed, "release");
    std::vector<std::uint64_t> row(m.n_neurons + 1, 0);
    origin.projection.assign(proj.begin(), proj.end());
    for (std::size_t g = 0; g < m.n_neurons; ++g) {
        for (std::uint64_t k = s.row[g]; k < s.row[g + 1]; ++k) {
            const auto& pl = plans[proj[k]];
            const std::int64_t stp = pl.stp_slot(g);
            const auto release = static_cast<float>(pl.spec->release_probability);
            if (k == s.row[g] || delay[k] != delay[k - 1] || stp != s.segment_stp.back() || pl.stdp_rule != m.stdp.segment_rule.back() ||
                release != s.segment_release.back()) {
                s.segment.push_back(k);
                s.segment_delay.push_back(delay[k]);
                s.segment_stp.push_back(stp);
                s.segment_release.push_back(release);
                m.stdp.segment_rule.push_back(pl.stdp_rule);
            }
        }
        row[g + 1] = s.segment.size();
    }
    s.segment.push_back(total);
    s.row = std::move(row);
    m.max_delay_steps = 1;
    for (const auto& pl : plans) m.max_delay_steps = std::max(m.max_delay_steps, pl.max_delay);

    index_plastic_inputs(m);
    index_short_term(m);
    return origin;
}

}  // namespace neuroloop::brain
