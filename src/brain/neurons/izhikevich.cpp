// Izhikevich simple model (Izhikevich 2003).
//
//   dv/dt = 0.04 v² + 5 v + 140 − u + I
//   du/dt = a (b v − u)
//   v ≥ 30 mV  →  spike, v ← c, u ← u + d
//
// | parameter | default | unit  |
// |-----------|---------|-------|
// | a         | 0.02    | 1/ms  |
// | b         | 0.2     | 1/ms  |
// | c_mV      | −65     | mV    |
// | d         | 8       | mV/ms |
// | v_peak_mV | 30      | mV    |
//
// The model's current I is dimensionless (mV/ms): an injected or synaptic current of 1 nA counts
// as I = 1, so a stimulus `amplitude_nA: 10` is Izhikevich's I = 10. State: v [mV], u [mV/ms],
// initially v = c, u = b·c. Integrators: `rk2` (Heun; the default) or `euler`.
#include <cmath>

#include "../param_reader.hpp"
#include "model_support.hpp"
#include "neuron_models.hpp"

namespace neuroloop::brain {

namespace {

enum class integrator { euler, rk2 };

class izhikevich final : public neuron_model {
public:
    explicit izhikevich(const model_args& a) : receptors_(a.receptors), dt_(a.dt_ms) {
        param_reader p(a.spec.params, a.spec.loc);
        a_ = p.get("a", 0.02);
        b_ = p.get("b", 0.2);
        c_ = p.get("c_mV", -65);
        d_ = p.get("d", 8);
        v_peak_ = p.get("v_peak_mV", 30);
        p.finish();
        method_ = pick_integrator(a.spec, {{"euler", integrator::euler}, {"rk2", integrator::rk2}}, integrator::rk2);
    }

    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {c_, b_ * c_}; }

    void advance(neuron_block& b) const override {
        double* v = b.vars[0];
        double* u = b.vars[1];
        std::size_t n = 0;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            const auto [g_syn, ge_syn] = step_conductances(receptors_, b.g, b.g_aux, b.input, i);
            const double v0 = v[i], u0 = u[i];
            // pA → the model's units (1 nA = 1)
            const auto current = [&, g_syn = g_syn, ge_syn = ge_syn](double vv) { return (ge_syn - g_syn * vv + b.i_ext[i]) * 1e-3; };
            const double k1v = dv(v0, u0) + current(v0), k1u = du(v0, u0);
            const double v1 = v0 + dt_ * k1v, u1 = u0 + dt_ * k1u;
            if (method_ == integrator::euler || v1 >= v_peak_) {
                v[i] = v1;  // a step that reaches the peak ends in the spike (see adex.cpp)
                u[i] = u1;
            } else {
                v[i] = v0 + 0.5 * dt_ * (k1v + dv(v1, u1) + current(v1));
                u[i] = u0 + 0.5 * dt_ * (k1u + du(v1, u1));
            }
            if (v[i] >= v_peak_) {
                v[i] = c_;
                u[i] += d_;
                b.fired[n++] = static_cast<std::uint32_t>(i);
            }
        }
        b.n_fired = n;
    }

private:
    static double dv(double v, double u) { return 0.04 * v * v + 5 * v + 140 - u; }
    double du(double v, double u) const { return a_ * (b_ * v - u); }

    inline static const std::vector<std::string> names_{"v", "u"};
    const receptor_table receptors_;  // a copy: the model outlives moves of the population list
    double dt_, a_, b_, c_, d_, v_peak_;
    integrator method_;
};

}  // namespace

std::unique_ptr<neuron_model> make_izhikevich(const model_args& a) { return std::make_unique<izhikevich>(a); }

}  // namespace neuroloop::brain
