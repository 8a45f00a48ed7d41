// Adaptive exponential integrate-and-fire neuron (Brette & Gerstner 2005).
//
//   C dv/dt = g_L (E_L − v) + g_L Δ_T exp((v − V_T)/Δ_T) − w + Σ_r g_r (E_r − v) + I_ext
//   τ_w dw/dt = a (v − E_L) − w
//   v ≥ V_cut  →  spike, v ← V_reset, w ← w + b, v held for t_ref
//
// | parameter   | default | unit |
// |-------------|---------|------|
// | C_pF        | 281     | pF   |
// | g_L_nS      | 30      | nS   |
// | E_L_mV      | −70.6   | mV   |
// | V_T_mV      | −50.4   | mV   |
// | Delta_T_mV  | 2       | mV   |
// | tau_w_ms    | 144     | ms   |
// | a_nS        | 4       | nS   |
// | b_nA        | 0.0805  | nA   |
// | V_reset_mV  | E_L     | mV   |
// | V_cut_mV    | 20      | mV   |
// | t_ref_ms    | 0       | ms   |
//
// State: v [mV], w [pA]. Integrators: `rk2` (Heun, second order; the default) or `euler`, with
// conductances and I_ext frozen over the step; a step whose Euler predictor crosses V_cut is
// taken as a first-order step ending in the spike. The exponential is capped far above any V_cut so
// a diverging neuron reaches the cut instead of overflowing.
#include <algorithm>
#include <cmath>

#include "../param_reader.hpp"
#include "model_support.hpp"
#include "neuron_models.hpp"

namespace neuroloop::brain {

namespace {

enum class integrator { euler, rk2 };

class adex final : public neuron_model {
public:
    explicit adex(const model_args& a) : receptors_(a.receptors), dt_(a.dt_ms) {
        param_reader p(a.spec.params, a.spec.loc);
        c_ = p.get("C_pF", 281, 1e-6);
        g_l_ = p.get("g_L_nS", 30, 1e-9);
        e_l_ = p.get("E_L_mV", -70.6);
        v_t_ = p.get("V_T_mV", -50.4);
        delta_t_ = p.get("Delta_T_mV", 2, 0);
        tau_w_ = p.get("tau_w_ms", 144, 1e-6);
        a_ = p.get("a_nS", 4);
        b_pA_ = p.get("b_nA", 0.0805) * 1000;
        v_reset_ = p.get("V_reset_mV", e_l_);
        // Δ_T = 0 is the limit of a sharp spike at V_T: a LIF with adaptation that fires there
        const double v_cut = p.get("V_cut_mV", 20);
        v_cut_ = delta_t_ > 0 ? v_cut : v_t_;
        const double t_ref = p.get("t_ref_ms", 0, 0);
        p.finish();
        ref_steps_ = static_cast<std::int32_t>(std::ceil(t_ref / dt_ - 1e-9));
        method_ = pick_integrator(a.spec, {{"euler", integrator::euler}, {"rk2", integrator::rk2}}, integrator::rk2);
    }

    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {e_l_, 0.0}; }

    void advance(neuron_block& b) const override {
        double* v = b.vars[0];
        double* w = b.vars[1];
        std::size_t n = 0;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            const auto [g_syn, ge_syn] = step_conductances(receptors_, b.g, b.g_aux, b.input, i);
            const double drive = ge_syn + b.i_ext[i];  // frozen over the step
            if (b.refractory[i] > 0 && --b.refractory[i] > 0) {
                w[i] += dt_ * dw(v[i], w[i]);
                continue;
            }
            const double v0 = v[i], w0 = w[i];
            const double k1v = dv(v0, w0, g_syn, drive), k1w = dw(v0, w0);
            const double v1 = v0 + dt_ * k1v, w1 = w0 + dt_ * k1w;
            if (method_ == integrator::euler || v1 >= v_cut_) {
                // a step that crosses V_cut ends in the spike: a second stage at the runaway v1
                // would corrupt w, so w takes the first-order step
                v[i] = v1;
                w[i] = w1;
            } else {
                v[i] = v0 + 0.5 * dt_ * (k1v + dv(v1, w1, g_syn, drive));
                w[i] = w0 + 0.5 * dt_ * (k1w + dw(v1, w1));
            }
            if (v[i] >= v_cut_) {
                v[i] = v_reset_;
                w[i] += b_pA_;
                b.refractory[i] = ref_steps_;
                b.fired[n++] = static_cast<std::uint32_t>(i);
            }
        }
        b.n_fired = n;
    }

private:
    double dv(double v, double w, double g_syn, double drive) const {
        const double spike = delta_t_ > 0 ? g_l_ * delta_t_ * std::exp(std::min((v - v_t_) / delta_t_, 200.0)) : 0.0;
        return (g_l_ * (e_l_ - v) + spike - w + drive - g_syn * v) / c_;
    }
    double dw(double v, double w) const { return (a_ * (v - e_l_) - w) / tau_w_; }

    inline static const std::vector<std::string> names_{"v", "w"};
    const receptor_table receptors_;  // a copy: the model outlives moves of the population list
    double dt_, c_, g_l_, e_l_, v_t_, delta_t_, tau_w_, a_, b_pA_, v_reset_, v_cut_;
    std::int32_t ref_steps_;
    integrator method_;
};

}  // namespace

std::unique_ptr<neuron_model> make_adex(const model_args& a) { return std::make_unique<adex>(a); }

}  // namespace neuroloop::brain
