// Conductance-based leaky integrate-and-fire neuron.
//
//   C dv/dt = g_L (E_L − v) + Σ_r g_r (E_r − v) + Σ_c I_c + I_ext
//   g_r, I_c: receptor time courses (exponential, alpha, dual-exponential) stepped by w per spike
//   v > V_th  →  spike, v ← V_reset, v held for t_ref
//
// | parameter   | default | unit |
// |-------------|---------|------|
// | C_pF        | 200     | pF   |
// | g_L_nS      | 10      | nS   |
// | E_L_mV      | −60     | mV   |
// | V_th_mV     | −50     | mV   |
// | V_reset_mV  | −60     | mV   |
// | t_ref_ms    | 5       | ms   |
//
// Receptors follow their exact propagators (exponential, alpha, dual-exponential; conductance or
// current); v is advanced with the population's
// integrator: `euler` (forward Euler, the benchmark convention) or `exponential_euler` (exact for
// v at frozen conductances, stable for any dt).
#include <algorithm>
#include <cmath>

#include "../param_reader.hpp"
#include "model_support.hpp"
#include "neuron_models.hpp"

namespace neuroloop::brain {

namespace {

enum class integrator { euler, exponential_euler };

class lif_cond final : public neuron_model {
public:
    explicit lif_cond(const model_args& a) : receptors_(a.receptors) {
        param_reader p(a.spec.params, a.spec.loc);
        c_pF_ = p.get("C_pF", 200, 1e-6);
        g_l_ = p.get("g_L_nS", 10, 1e-9);
        e_l_ = p.get("E_L_mV", -60);
        v_th_ = p.get("V_th_mV", -50);
        v_reset_ = p.get("V_reset_mV", -60);
        const double t_ref = p.get("t_ref_ms", 5, 0);
        p.finish();
        dt_ = a.dt_ms;
        // held for the steps whose start lies inside [t_spike, t_spike + t_ref)
        ref_steps_ = static_cast<std::int32_t>(std::ceil(t_ref / dt_ - 1e-9));
        method_ = pick_integrator(a.spec, {{"euler", integrator::euler}, {"exponential_euler", integrator::exponential_euler}},
                                  integrator::exponential_euler);
    }

    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {e_l_}; }

    void advance(neuron_block& b) const override {
        if (method_ == integrator::euler) return dispatch<integrator::euler>(b);
        return dispatch<integrator::exponential_euler>(b);
    }

private:
    template <integrator Method>
    void dispatch(neuron_block& b) const {
        // alpha, dual-exponential and current receptors take the general (scalar) receptor step
        if (!receptors_.all_exponential_conductances()) return run<Method, 0, true>(b);
        switch (receptors_.size()) {  // fixed receptor counts let the compiler unroll and vectorise
            case 1: return run<Method, 1, false>(b);
            case 2: return run<Method, 2, false>(b);
            default: return run<Method, 0, false>(b);
        }
    }

    template <integrator Method, std::size_t FixedR, bool General>
    void run(neuron_block& b) const {
        // locals and restrict pointers: the vectoriser must see that nothing aliases
        const std::size_t nr = FixedR ? FixedR : receptors_.size();
        constexpr std::size_t local = FixedR ? FixedR : 1;
        double decay_local[local], e_rev_local[local];
        for (std::size_t r = 0; r < local && r < nr; ++r) decay_local[r] = receptors_.decay[r], e_rev_local[r] = receptors_.e_rev_mV[r];
        const double* __restrict decay = FixedR ? decay_local : receptors_.decay.data();
        const double* __restrict e_rev = FixedR ? e_rev_local : receptors_.e_rev_mV.data();
        double* __restrict v = b.vars[0];
        double* __restrict g = b.g;
        double* __restrict in = b.input;
        const double* __restrict i_ext = b.i_ext;
        std::int32_t* __restrict ref = b.refractory;
        const double dt_over_c = dt_ / c_pF_, g_l = g_l_, gl_el = g_l_ * e_l_;
        const std::size_t begin = b.begin, end = b.end;
        for (std::size_t i = begin; i < end; ++i) {
            double g_sum = g_l, ge_sum = gl_el;
            if constexpr (General) {
                const auto [gs, drive] = step_conductances(receptors_, g, b.g_aux, in, i);
                g_sum += gs;
                ge_sum += drive;
            } else {
                for (std::size_t r = 0; r < nr; ++r) {
                    const double gr = g[i * nr + r] * decay[r] + in[i * nr + r];
                    in[i * nr + r] = 0;
                    g[i * nr + r] = gr;
                    g_sum += gr;
                    ge_sum += gr * e_rev[r];
                }
            }
            const double vi = v[i];
            double vn;
            if constexpr (Method == integrator::euler) {
                vn = vi + dt_over_c * (ge_sum - g_sum * vi + i_ext[i]);
            } else {
                const double v_inf = (ge_sum + i_ext[i]) / g_sum;
                vn = v_inf + (vi - v_inf) * std::exp(-dt_over_c * g_sum);
            }
            const std::int32_t left = ref[i] > 0 ? ref[i] - 1 : 0;
            ref[i] = left;
            v[i] = left > 0 ? vi : vn;
        }
        const double v_th = v_th_, v_reset = v_reset_;
        std::size_t n = 0;
        for (std::size_t i = begin; i < end; ++i) {
            if (v[i] > v_th && ref[i] == 0) {
                v[i] = v_reset;
                ref[i] = ref_steps_;
                b.fired[n++] = static_cast<std::uint32_t>(i);
            }
        }
        b.n_fired = n;
    }

    inline static const std::vector<std::string> names_{"v"};
    const receptor_table receptors_;  // a copy: the model outlives moves of the population list
    double c_pF_, g_l_, e_l_, v_th_, v_reset_, dt_;
    std::int32_t ref_steps_;
    integrator method_;
};

}  // namespace

std::unique_ptr<neuron_model> make_lif_cond(const model_args& a) { return std::make_unique<lif_cond>(a); }

}  // namespace neuroloop::brain
