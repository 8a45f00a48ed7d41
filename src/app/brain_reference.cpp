// The bare loop: per dt, every neuron's conductances decay and take the inputs of the step
// before, its membrane is stepped and tested for a spike; then each spike adds its weights into
// the next step's inputs. At N threads each takes a range of neurons and a barrier a step, as
// the engine's partitions do, so an entry is compared with the bare loop at its own thread count. The same equations, initial state and synapses as the model, so the
// two fire alike and do the same number of synaptic events.
#include "brain_reference.hpp"

#include <algorithm>
#include <barrier>
#include <chrono>
#include <cmath>
#include <thread>

#include "brain/draw.hpp"

namespace neuroloop::app {

namespace {

double param_or(const brain::param_map& p, const char* name, double fallback) {
    const auto it = p.find(name);
    return it == p.end() ? fallback : it->second.value;
}

// x / (1 − e^{−x/k}), continuous at x = 0
double linoid(double x, double k) { return std::abs(x) < 1e-7 ? k : x / (1 - std::exp(-x / k)); }

double gate_step(double x, double a, double b, double dt) {
    const double inf = a / (a + b);
    return inf + (x - inf) * std::exp(-dt * (a + b));
}

}  // namespace

brain_reference::brain_reference(const brain::brain_spec& spec, const brain::brain_model& m) : dt_ms_(m.dt_ms), n_(m.n_neurons) {
    if (!m.stimuli.empty() || !m.stdp.empty() || m.short_term.size() > 0 || !m.decoded.empty())
        why_not_ = "stimuli, plasticity or decoders";
    if (why_not_.empty()) read_groups(spec, m);
    if (why_not_.empty()) read_synapses(m);
    if (why_not_.empty()) read_initial_state(m);
}

void brain_reference::read_groups(const brain::brain_spec& spec, const brain::brain_model& m) {
    for (std::size_t p = 0; p < m.populations.size(); ++p) {
        const auto& pop = m.populations[p];
        const auto& ps = spec.populations[p];
        const auto& r = pop.receptors;
        if (!r.all_exponential_conductances()) return void(why_not_ = pop.name + ": not all receptors exponential conductances");
        if (r.size() < 1 || r.size() > 4) return void(why_not_ = pop.name + ": not 1 to 4 receptors");
        if (p == 0) decay_ = r.decay, e_rev_ = r.e_rev_mV;
        if (r.decay != decay_ || r.e_rev_mV != e_rev_) return void(why_not_ = pop.name + ": receptors unlike the first population's");
        group g;
        g.first = pop.first;
        g.size = pop.size;
        const auto& q = ps.params;
        if (ps.model == "lif_cond" && (ps.integrator == "euler" || ps.integrator.empty() || ps.integrator == "exponential_euler")) {
            g.k = ps.integrator == "euler" ? kind::lif_euler : kind::lif_exponential_euler;
            g.c = param_or(q, "C_pF", 200), g.g_l = param_or(q, "g_L_nS", 10), g.e_l = param_or(q, "E_L_mV", -60);
            g.v_th = param_or(q, "V_th_mV", -50), g.v_reset = param_or(q, "V_reset_mV", -60);
            g.ref_steps = static_cast<std::int32_t>(std::ceil(param_or(q, "t_ref_ms", 5) / dt_ms_ - 1e-9));
        } else if (ps.model == "traub_miles" && ps.integrator == "exponential_euler" && ps.channels.empty()) {
            g.k = kind::traub_miles;
            const double area_cm2 = param_or(q, "area_um2", 20000) * 1e-8, to_n = area_cm2 * 1e6;  // per cm² → pF, nS
            g.c = param_or(q, "C_uF_cm2", 1) * to_n;
            g.g_na = param_or(q, "gNa_mS_cm2", 100) * to_n, g.g_k = param_or(q, "gK_mS_cm2", 30) * to_n, g.g_l = param_or(q, "gL_mS_cm2", 0.05) * to_n;
            g.e_na = param_or(q, "ENa_mV", 50), g.e_k = param_or(q, "EK_mV", -90), g.e_l = param_or(q, "EL_mV", -60);
            g.v_th = param_or(q, "V_th_mV", -20), g.v_t = param_or(q, "VT_mV", -63);
        } else {
            return void(why_not_ = pop.name + ": model " + ps.model + " has no bare loop");
        }
        groups_.push_back(g);
    }
}

void brain_reference::read_synapses(const brain::brain_model& m) {
    const auto& s = m.synapses;
    const std::size_t nr = decay_.size();
    row_.assign(n_ + 1, 0);
    target_.reserve(s.size());
    weight_.reserve(s.size());
    for (std::size_t pre = 0; pre < n_; ++pre) {
        for (std::uint64_t seg = s.row[pre]; seg < s.row[pre + 1]; ++seg) {
            if (s.segment_delay[seg] != 1) return void(why_not_ = "a delay longer than one step");
            if (s.segment_release[seg] < 1) return void(why_not_ = "stochastic synapses");
            for (std::uint64_t k = s.segment[seg]; k < s.segment[seg + 1]; ++k) {
                // the model's input index (input_base + local · nr + r) as receptor · n + neuron
                const std::size_t t = s.target[k];
                std::size_t p = 0;
                while (p + 1 < m.populations.size() && m.populations[p + 1].input_base <= t) ++p;
                const auto& pop = m.populations[p];
                const std::size_t local = (t - pop.input_base) / nr, r = (t - pop.input_base) % nr;
                target_.push_back(static_cast<std::uint32_t>(r * n_ + pop.first + local));
                weight_.push_back(s.weight[k]);
            }
        }
        row_[pre + 1] = target_.size();
    }
}

void brain_reference::read_initial_state(const brain::brain_model& m) {
    const std::size_t nr = decay_.size();
    v0_.assign(n_, 0), m0_.assign(n_, 0), h0_.assign(n_, 0), n0_.assign(n_, 0), g0_.assign(nr * n_, 0);
    std::vector<double>* columns[] = {&v0_, &m0_, &h0_, &n0_};
    for (const auto& pop : m.populations) {
        // the model's defaults, then its init draws from the same streams as brain_state's
        const auto& names = pop.model->state_names();
        const auto defaults = pop.model->default_state();
        for (std::size_t c = 0; c < names.size() && c < 4; ++c) std::fill_n(columns[c]->begin() + static_cast<std::ptrdiff_t>(pop.first), pop.size, defaults[c]);
        for (const auto& [var, dist] : pop.init) {
            const auto it = std::find(names.begin(), names.end(), var);
            if (it != names.end() && it - names.begin() < 4) {
                core::rng_stream rng(m.seed, "init." + pop.name + "." + var);
                auto& col = *columns[it - names.begin()];
                for (std::size_t i = 0; i < pop.size; ++i) col[pop.first + i] = brain::draw(dist, rng);
                continue;
            }
            for (std::size_t r = 0; r < nr; ++r) {
                if (var != "g" && var != "g_" + pop.receptors.names[r]) continue;
                core::rng_stream rng(m.seed, "init." + pop.name + ".g_" + pop.receptors.names[r]);
                for (std::size_t i = 0; i < pop.size; ++i) g0_[r * n_ + pop.first + i] = brain::draw(dist, rng);
            }
        }
    }
}

// One state a population steps: receptor-major conductances and inputs ([r · n + i]), so
// that every loop below runs over contiguous arrays and vectorises like the engine's own.
struct bare_state {
    double *v, *m, *h, *nk, *g, *in;
    std::int32_t* ref;
    std::size_t n;
};

namespace {

// the receptors' constants as locals and the arrays as restrict pointers: the vectoriser must
// see that nothing aliases
template <std::size_t R>
struct receptors {
    double decay[R], e_rev[R];
    double* __restrict g;
    double* __restrict in;
    std::size_t n;
    receptors(const bare_state& s, const double* d, const double* e) : g(s.g), in(s.in), n(s.n) {
        for (std::size_t r = 0; r < R; ++r) decay[r] = d[r], e_rev[r] = e[r];
    }
    void step(std::size_t i, double& g_syn, double& drive) const {
        for (std::size_t r = 0; r < R; ++r) {
            const double gr = g[r * n + i] * decay[r] + in[r * n + i];
            in[r * n + i] = 0;
            g[r * n + i] = gr;
            g_syn += gr;
            drive += gr * e_rev[r];
        }
    }
};

template <std::size_t R, bool Euler, class Group>
std::size_t step_lif(const Group& p, std::size_t lo, std::size_t hi, const bare_state& s, const double* decay, const double* e_rev, double dt, std::uint32_t* fired) {
    const receptors<R> rec(s, decay, e_rev);
    double* __restrict v = s.v;
    std::int32_t* __restrict ref = s.ref;
    const double c = p.c, g_l = p.g_l, gl_el = p.g_l * p.e_l;
    for (std::size_t i = lo; i < hi; ++i) {
        double g_syn = g_l, drive = gl_el;
        rec.step(i, g_syn, drive);
        const double v0 = v[i];
        double vn;
        if constexpr (Euler) {
            vn = v0 + dt / c * (drive - g_syn * v0);
        } else {
            const double v_inf = drive / g_syn;
            vn = v_inf + (v0 - v_inf) * std::exp(-dt / c * g_syn);
        }
        const std::int32_t left = ref[i] > 0 ? ref[i] - 1 : 0;
        ref[i] = left;
        v[i] = left > 0 ? v0 : vn;
    }
    std::size_t n = 0;
    for (std::size_t i = lo; i < hi; ++i)
        if (v[i] > p.v_th && ref[i] == 0) {
            v[i] = p.v_reset;
            ref[i] = p.ref_steps;
            fired[n++] = static_cast<std::uint32_t>(i);
        }
    return n;
}

template <std::size_t R, class Group>
std::size_t step_traub_miles(const Group& p, std::size_t lo, std::size_t hi, const bare_state& s, const double* decay, const double* e_rev, double dt, std::uint32_t* fired) {
    const receptors<R> rec(s, decay, e_rev);
    std::size_t n = 0;
    for (std::size_t i = lo; i < hi; ++i) {
        double g_syn = 0, drive = 0;
        rec.step(i, g_syn, drive);
        const double v0 = s.v[i], u = v0 - p.v_t, m = s.m[i], h = s.h[i], nk = s.nk[i];
        const double am = 0.32 * linoid(u - 13, 4), bm = 0.28 * linoid(40 - u, 5);
        const double ah = 0.128 * std::exp((17 - u) / 18), bh = 4 / (1 + std::exp((40 - u) / 5));
        const double an = 0.032 * linoid(u - 15, 5), bn = 0.5 * std::exp((10 - u) / 40);
        const double gna = p.g_na * m * m * m * h, gk = p.g_k * nk * nk * nk * nk;
        const double gt = gna + gk + p.g_l + g_syn, v_inf = (gna * p.e_na + gk * p.e_k + p.g_l * p.e_l + drive) / gt;
        s.v[i] = v_inf + (v0 - v_inf) * std::exp(-dt * gt / p.c);
        s.m[i] = gate_step(m, am, bm, dt), s.h[i] = gate_step(h, ah, bh, dt), s.nk[i] = gate_step(nk, an, bn, dt);
        if (v0 < p.v_th && s.v[i] >= p.v_th) fired[n++] = static_cast<std::uint32_t>(i);
    }
    return n;
}

}  // namespace

template <std::size_t R>
std::size_t brain_reference::step_group(const group& p, std::size_t lo, std::size_t hi, const bare_state& s, std::uint32_t* fired) const {
    switch (p.k) {
        case kind::lif_euler: return step_lif<R, true>(p, lo, hi, s, decay_.data(), e_rev_.data(), dt_ms_, fired);
        case kind::lif_exponential_euler: return step_lif<R, false>(p, lo, hi, s, decay_.data(), e_rev_.data(), dt_ms_, fired);
        case kind::traub_miles: return step_traub_miles<R>(p, lo, hi, s, decay_.data(), e_rev_.data(), dt_ms_, fired);
    }
    return 0;
}

namespace {

// One thread's share of the bare loop: a range of neurons, the synapses onto them, and its
// spikes of the last two steps (by step parity, so one barrier a step suffices: a buffer is
// rewritten only after every thread has passed the next barrier, i.e. finished reading it).
struct alignas(64) lane {
    std::size_t lo = 0, hi = 0;
    std::vector<std::uint64_t> row;  // by presynaptic neuron
    std::vector<std::uint32_t> target;
    std::vector<float> weight;
    std::vector<std::uint32_t> fired[2];
    std::size_t n_fired[2] = {0, 0};
    std::uint64_t events = 0, spikes = 0;
};

}  // namespace

reference_run brain_reference::run(double duration_s, std::size_t threads) const {
    const std::size_t nr = decay_.size(), n_lanes = std::max<std::size_t>(1, std::min(threads, n_));
    std::vector<double> v = v0_, m = m0_, h = h0_, nk = n0_, g = g0_, in(nr * n_, 0.0);
    std::vector<std::int32_t> ref(n_, 0);
    const bare_state s{v.data(), m.data(), h.data(), nk.data(), g.data(), in.data(), ref.data(), n_};
    // set up untimed: each lane delivers only onto its own neurons, so no two threads write one input
    std::vector<lane> lanes(n_lanes);
    for (std::size_t k = 0; k < n_lanes; ++k) {
        lane& l = lanes[k];
        l.lo = k * n_ / n_lanes, l.hi = (k + 1) * n_ / n_lanes;
        l.row.assign(n_ + 1, 0);
        for (std::size_t pre = 0; pre < n_; ++pre) {
            for (std::uint64_t j = row_[pre]; j < row_[pre + 1]; ++j) {
                const std::size_t post = target_[j] % n_;
                if (post < l.lo || post >= l.hi) continue;
                l.target.push_back(target_[j]);
                l.weight.push_back(weight_[j]);
            }
            l.row[pre + 1] = l.target.size();
        }
        l.fired[0].resize(l.hi - l.lo), l.fired[1].resize(l.hi - l.lo);
    }
    const auto steps = static_cast<std::uint64_t>(std::llround(duration_s * 1e3 / dt_ms_));
    std::barrier sync(static_cast<std::ptrdiff_t>(n_lanes));
    const auto work = [&](lane& l) {
        double* __restrict input = in.data();
        for (std::uint64_t step = 0; step < steps; ++step) {
            const int parity = static_cast<int>(step & 1);
            std::size_t n_fired = 0;
            for (const auto& p : groups_) {
                const std::size_t lo = std::max(l.lo, p.first), hi = std::min(l.hi, p.first + p.size);
                if (lo >= hi) continue;
                std::uint32_t* f = l.fired[parity].data() + n_fired;
                n_fired += nr == 1   ? step_group<1>(p, lo, hi, s, f)
                           : nr == 2 ? step_group<2>(p, lo, hi, s, f)
                           : nr == 3 ? step_group<3>(p, lo, hi, s, f)
                                     : step_group<4>(p, lo, hi, s, f);
            }
            l.n_fired[parity] = n_fired;
            l.spikes += n_fired;
            if (n_lanes > 1) sync.arrive_and_wait();
            const std::uint64_t* row = l.row.data();
            const std::uint32_t* target = l.target.data();
            const float* weight = l.weight.data();
            std::uint64_t events = 0;
            for (const lane& from : lanes) {
                const std::uint32_t* fired = from.fired[parity].data();
                for (std::size_t k = 0, n = from.n_fired[parity]; k < n; ++k) {
                    const std::uint32_t pre = fired[k];
                    for (std::uint64_t j = row[pre]; j < row[pre + 1]; ++j) input[target[j]] += weight[j];
                    events += row[pre + 1] - row[pre];
                }
            }
            l.events += events;
        }
    };
    const auto t0 = std::chrono::steady_clock::now();
    {
        std::vector<std::jthread> helpers;
        for (std::size_t k = 1; k < n_lanes; ++k) helpers.emplace_back([&, k] { work(lanes[k]); });
        work(lanes[0]);
    }
    reference_run out;
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.neuron_updates = steps * n_;
    for (const auto& l : lanes) out.synaptic_events += l.events, out.spikes += l.spikes;
    return out;
}

}  // namespace neuroloop::app
