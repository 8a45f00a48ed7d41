// Hodgkin–Huxley neurons, single compartment, with compiled Na/K/leak channel sets:
//   hh           the squid axon (Hodgkin & Huxley 1952, V in mV, rest −65 mV), rates below
//   traub_miles  Traub & Miles 1991 as in the COBAHH benchmark: area 20 000 µm², ḡ_Na 100,
//                ḡ_K 30, g_L 0.05 mS/cm², E_Na 50, E_K −90, E_L −60 mV, V_T −63 mV (`VT_mV`),
//                spikes at −20 mV; α_m = 0.32(13−u)/(e^{(13−u)/4}−1), β_m = 0.28(u−40)/(e^{(u−40)/5}−1),
//                α_h = 0.128 e^{(17−u)/18}, β_h = 4/(1+e^{(40−u)/5}), α_n = 0.032(15−u)/(e^{(15−u)/5}−1),
//                β_n = 0.5 e^{(10−u)/40}, u = V − V_T
//
//   C dV/dt = ḡ_Na m³h (E_Na − V) + ḡ_K n⁴ (E_K − V) + g_L (E_L − V) + Σ_r g_r (E_r − V) + I_ext
//   dx/dt = α_x(V)(1 − x) − β_x(V) x,  x ∈ {m, h, n}
//   α_m = 0.1(V+40)/(1−e^{−(V+40)/10})   β_m = 4 e^{−(V+65)/18}
//   α_h = 0.07 e^{−(V+65)/20}            β_h = 1/(1+e^{−(V+35)/10})
//   α_n = 0.01(V+55)/(1−e^{−(V+55)/10})  β_n = 0.125 e^{−(V+65)/80}
//   a spike is an upward crossing of V_th; there is no reset
//
// | parameter (hh) | default  | unit    |
// |---------------|----------|---------|
// | C_uF_cm2      | 1        | µF/cm²  |
// | gNa_mS_cm2    | 120      | mS/cm²  |
// | gK_mS_cm2     | 36       | mS/cm²  |
// | gL_mS_cm2     | 0.3      | mS/cm²  |
// | ENa_mV        | 50       | mV      |
// | EK_mV         | −77      | mV      |
// | EL_mV         | −54.387  | mV      |
// | area_um2      | 10000    | µm²     |  (at 10⁴ µm², 1 nA is 10 µA/cm²)
// | V_th_mV       | 0        | mV      |
//
// Declared channels (population key `channels`, brain.channels) add ḡ Π x^p (E − V) with their
// gates, named <channel>_<gate>, stepped from tabulated x∞, τ like the compiled ones; calcium
// channels fill a pool `ca` (params ca_tau_ms 80, ca_rest_uM 0.05, ca_shell_um 0.1; see
// channel_set.hpp) that calcium-gated ones sense. Gates start at their steady state for the
// resting V. Integrators:
//   exponential_euler  Rush–Larsen: every variable advanced exactly with the others frozen at the
//                      start of the step (first order; Brian 2's scheme)
//   crank_nicolson     Strang splitting (the default): gates exactly over dt/2 at V_n, V by
//                      Crank–Nicolson with those gates, gates over dt/2 at V_{n+1} (second order)
#include <algorithm>
#include <cmath>

#include "../param_reader.hpp"
#include "channel_set.hpp"
#include "model_support.hpp"
#include "neuron_models.hpp"

namespace neuroloop::brain {

namespace {

enum class integrator { exponential_euler, crank_nicolson };

// x / (1 − e^{−x/k}), continuous at x = 0; a select, not a branch, so that loops vectorise
inline double linoid(double x, double k) {
    const double near_zero = std::abs(x) < 1e-7 ? 1e-7 : x;
    const double value = near_zero / (1 - std::exp(-near_zero / k));
    return std::abs(x) < 1e-7 ? k : value;
}

struct rates {
    double am, bm, ah, bh, an, bn;
};

// Hodgkin & Huxley 1952, V in mV, rest −65 mV
struct squid {
    static constexpr const char* name = "hh";
    static constexpr double area_um2 = 10000, gna = 120, gk = 36, gl = 0.3, ena = 50, ek = -77, el = -54.387, v_rest = -65, v_th = 0;
    static constexpr bool uses_vt = false;
    static rates at(double v, double) {
        return {0.1 * linoid(v + 40, 10), 4 * std::exp(-(v + 65) / 18), 0.07 * std::exp(-(v + 65) / 20),
                1 / (1 + std::exp(-(v + 35) / 10)), 0.01 * linoid(v + 55, 10), 0.125 * std::exp(-(v + 65) / 80)};
    }
};

// Traub & Miles 1991 as in the COBAHH benchmark (Brette et al. 2007), shifted by V_T
struct traub_miles {
    static constexpr const char* name = "traub_miles";
    static constexpr double area_um2 = 20000, gna = 100, gk = 30, gl = 0.05, ena = 50, ek = -90, el = -60, v_rest = -60, v_th = -20;
    static constexpr bool uses_vt = true;
    static rates at(double v, double vt) {
        const double u = v - vt;
        return {0.32 * linoid(u - 13, 4), 0.28 * linoid(40 - u, 5), 0.128 * std::exp((17 - u) / 18),
                4 / (1 + std::exp((40 - u) / 5)), 0.032 * linoid(u - 15, 5), 0.5 * std::exp((10 - u) / 40)};
    }
};

// exact update of dx/dt = α(1 − x) − βx over dt at frozen rates
double gate_step(double x, double a, double b, double dt) {
    const double s = a + b, inf = a / s;
    return inf + (x - inf) * std::exp(-dt * s);
}

template <class Channels>
class hh final : public neuron_model {
public:
    explicit hh(const model_args& a) : receptors_(a.receptors), dt_(a.dt_ms) {
        param_reader p(a.spec.params, a.spec.loc);
        const double area_cm2 = p.get("area_um2", Channels::area_um2, 1e-6) * 1e-8;
        c_ = p.get("C_uF_cm2", 1, 1e-9) * area_cm2 * 1e6;  // µF → pF
        g_na_ = p.get("gNa_mS_cm2", Channels::gna, 0) * area_cm2 * 1e6;  // mS → nS
        g_k_ = p.get("gK_mS_cm2", Channels::gk, 0) * area_cm2 * 1e6;
        g_l_ = p.get("gL_mS_cm2", Channels::gl, 0) * area_cm2 * 1e6;
        e_na_ = p.get("ENa_mV", Channels::ena);
        e_k_ = p.get("EK_mV", Channels::ek);
        e_l_ = p.get("EL_mV", Channels::el);
        v_th_ = p.get("V_th_mV", Channels::v_th);
        if constexpr (Channels::uses_vt) v_t_ = p.get("VT_mV", -63);
        calcium_params ca{area_cm2 * 1e8, p.get("ca_shell_um", 0.1, 1e-6), p.get("ca_tau_ms", 80, 1e-6), p.get("ca_rest_uM", 0.05, 0)};
        p.finish();
        for (const auto& ch : a.channels) declared_.place(ch.table, ch.g_mS_cm2 * area_cm2 * 1e6, 0, "", names_);
        declared_.add_pool_if_needed(0, ca, "", names_);
        current_names_ = {"i_Na", "i_K", "i_L"};
        current_names_.insert(current_names_.end(), declared_.current_names().begin(), declared_.current_names().end());
        method_ = pick_integrator(a.spec, {{"exponential_euler", integrator::exponential_euler}, {"crank_nicolson", integrator::crank_nicolson}},
                                  integrator::crank_nicolson);
    }

    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override {
        const rates r = Channels::at(Channels::v_rest, v_t_);
        std::vector<double> s{Channels::v_rest, r.am / (r.am + r.bm), r.ah / (r.ah + r.bh), r.an / (r.an + r.bn)};
        declared_.initial({Channels::v_rest}, s);
        return s;
    }
    bool takes_channels() const override { return true; }
    const std::vector<std::string>& current_names() const override { return current_names_; }
    double current(std::size_t k, const double* const* vars, std::size_t i) const override {
        const double v = vars[0][i], m = vars[1][i], h = vars[2][i], n = vars[3][i];
        switch (k) {
            case 0: return g_na_ * m * m * m * h * (e_na_ - v);
            case 1: return g_k_ * n * n * n * n * (e_k_ - v);
            case 2: return g_l_ * (e_l_ - v);
            default: return declared_.current_pA(k - 3, vars, i);
        }
    }

    void advance(neuron_block& b) const override {
        // chunks of 64: the synaptic conductances first, then the membranes in a loop of plain
        // arithmetic over all 64 lanes (a short chunk is padded), which the compiler vectorises,
        // exp included (this file is built with fast math). Every neuron takes the same vector
        // path wherever the chunks and the threads' ranges begin, so results do not depend on them.
        alignas(64) double g_syn[chunk], drive[chunk], v0[chunk];
        double* v = b.vars[0];
        std::size_t fired = 0;
        for (std::size_t start = b.begin; start < b.end; start += chunk) {
            const std::size_t n = std::min(chunk, b.end - start);
            for (std::size_t k = 0; k < n; ++k) {
                const auto [g, ge] = step_conductances(receptors_, b.g, b.g_aux, b.input, start + k);
                g_syn[k] = g, drive[k] = ge + b.i_ext[start + k], v0[k] = v[start + k];
            }
            if (method_ == integrator::exponential_euler && declared_.empty())
                euler_compiled(b.vars, start, n, g_syn, drive);
            else
                for (std::size_t k = 0; k < n; ++k) step_one(b.vars, start + k, g_syn[k], drive[k]);
            for (std::size_t k = 0; k < n; ++k)
                if (v0[k] < v_th_ && v[start + k] >= v_th_) b.fired[fired++] = static_cast<std::uint32_t>(start + k);
        }
        b.n_fired = fired;
    }

private:
    static constexpr std::size_t chunk = 64;


    // exponential Euler for n ≤ chunk neurons from `first` with the compiled channels only
    void euler_compiled(double* const* vars, std::size_t first, std::size_t n, double* g_syn, double* drive) const {
        alignas(64) double v[chunk], m[chunk], h[chunk], nk[chunk];
        for (std::size_t k = 0; k < chunk; ++k) {
            const std::size_t i = first + (k < n ? k : 0);  // padding repeats the first neuron
            v[k] = vars[0][i], m[k] = vars[1][i], h[k] = vars[2][i], nk[k] = vars[3][i];
            if (k >= n) g_syn[k] = g_syn[0], drive[k] = drive[0];
        }
        for (std::size_t k = 0; k < chunk; ++k) {
            const double v0 = v[k];
            const rates r = Channels::at(v0, v_t_);
            const double gna = g_na_ * m[k] * m[k] * m[k] * h[k], gk = g_k_ * nk[k] * nk[k] * nk[k] * nk[k];
            const double g = gna + gk + g_l_ + g_syn[k], ge = gna * e_na_ + gk * e_k_ + g_l_ * e_l_ + drive[k];
            const double v_inf = ge / g;
            v[k] = v_inf + (v0 - v_inf) * std::exp(-dt_ * g / c_);
            m[k] = gate_step(m[k], r.am, r.bm, dt_);
            h[k] = gate_step(h[k], r.ah, r.bh, dt_);
            nk[k] = gate_step(nk[k], r.an, r.bn, dt_);
        }
        for (std::size_t k = 0; k < n; ++k)
            vars[0][first + k] = v[k], vars[1][first + k] = m[k], vars[2][first + k] = h[k], vars[3][first + k] = nk[k];
    }

    void step_one(double* const* vars, std::size_t i, double g_syn, double drive) const {
        double* v = vars[0];
        const double v0 = v[i];
        if (method_ == integrator::exponential_euler) {
            const auto [g, ge] = membrane(vars, i, g_syn, drive);
            const double v_inf = ge / g;
            step_gates(vars, i, v0, dt_);  // before V moves: the declared gates read it
            v[i] = v_inf + (v0 - v_inf) * std::exp(-dt_ * g / c_);
        } else {
            step_gates(vars, i, v0, dt_ / 2);
            const auto [g, ge] = membrane(vars, i, g_syn, drive);
            // C (V1 − V0)/dt = ge − g (V0 + V1)/2
            v[i] = (v0 * (c_ / dt_ - g / 2) + ge) / (c_ / dt_ + g / 2);
            step_gates(vars, i, v[i], dt_ / 2);
        }
        declared_.step_calcium(vars, i, dt_);
    }

    // every gate of neuron i exactly over dt_part at frozen v: the compiled ones from their
    // rates, the declared ones from their tables (at v, which column 0 holds)
    void step_gates(double* const* vars, std::size_t i, double v, double dt_part) const {
        const rates r = Channels::at(v, v_t_);
        vars[1][i] = gate_step(vars[1][i], r.am, r.bm, dt_part);
        vars[2][i] = gate_step(vars[2][i], r.ah, r.bh, dt_part);
        vars[3][i] = gate_step(vars[3][i], r.an, r.bn, dt_part);
        declared_.step_gates(vars, i, dt_part);
    }

    // total conductance [nS] and Σ g·E + I [pA] at the present gates
    std::pair<double, double> membrane(const double* const* vars, std::size_t i, double g_syn, double drive) const {
        const double m = vars[1][i], h = vars[2][i], n = vars[3][i];
        const double gna = g_na_ * m * m * m * h, gk = g_k_ * n * n * n * n;
        double g = gna + gk + g_l_ + g_syn, ge = gna * e_na_ + gk * e_k_ + g_l_ * e_l_ + drive;
        declared_.add_conductances(vars, i, &g, &ge);
        return {g, ge};
    }

    std::vector<std::string> names_{"v", "m", "h", "n"}, current_names_;
    channel_set declared_;
    const receptor_table receptors_;  // a copy: the model outlives moves of the population list
    double dt_, c_, g_na_, g_k_, g_l_, e_na_, e_k_, e_l_, v_th_, v_t_ = 0;
    integrator method_;
};

}  // namespace

std::unique_ptr<neuron_model> make_hh(const model_args& a) { return std::make_unique<hh<squid>>(a); }
std::unique_ptr<neuron_model> make_traub_miles(const model_args& a) { return std::make_unique<hh<traub_miles>>(a); }

}  // namespace neuroloop::brain
