// Leaky integrator: a membrane without spikes, read by transfer functions (motor neurons that
// turn spike input into a smooth command, as seed 001's eye and head controllers).
//
//   C dv/dt = g_L (E_L − v) + Σ_r g_r (E_r − v) + Σ_c I_c + I_ext
//
// | parameter | default | unit |
// |-----------|---------|------|
// | C_pF      | 200     | pF   |
// | g_L_nS    | 10      | nS   |
// | E_L_mV    | 0       | mV   |
//
// Integrated exactly over each step at frozen inputs (exponential Euler), so any dt is stable.
#include <cmath>

#include "../param_reader.hpp"
#include "model_support.hpp"
#include "neuron_models.hpp"

namespace neuroloop::brain {

namespace {

class leaky_integrator final : public neuron_model {
public:
    explicit leaky_integrator(const model_args& a) : receptors_(a.receptors), dt_(a.dt_ms) {
        param_reader p(a.spec.params, a.spec.loc);
        c_ = p.get("C_pF", 200, 1e-6);
        g_l_ = p.get("g_L_nS", 10, 1e-9);
        e_l_ = p.get("E_L_mV", 0);
        p.finish();
        pick_integrator(a.spec, {{"exponential_euler", 0}}, 0);
    }
    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {e_l_}; }

    void advance(neuron_block& b) const override {
        double* v = b.vars[0];
        for (std::size_t i = b.begin; i < b.end; ++i) {
            const auto [g_syn, drive] = step_conductances(receptors_, b.g, b.g_aux, b.input, i);
            const double g = g_l_ + g_syn, v_inf = (g_l_ * e_l_ + drive + b.i_ext[i]) / g;
            v[i] = v_inf + (v[i] - v_inf) * std::exp(-dt_ * g / c_);
        }
        b.n_fired = 0;
    }

private:
    inline static const std::vector<std::string> names_{"v"};
    const receptor_table receptors_;  // a copy: the model outlives moves of the population list
    double dt_, c_, g_l_, e_l_;
};

}  // namespace

std::unique_ptr<neuron_model> make_leaky_integrator(const model_args& a) { return std::make_unique<leaky_integrator>(a); }

}  // namespace neuroloop::brain
