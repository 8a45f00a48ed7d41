// Current-based leaky integrate-and-fire neuron with exponential or alpha postsynaptic currents,
// NEST's iaf_psc_exp and iaf_psc_alpha, integrated exactly (Rotter & Diesmann 1999) as NEST does.
//
//   C dv/dt = −(C / τ_m)(v − E_L) + Σ_r I_r + I_e + I_ext,     dI_r/dt = −I_r / τ_r
//   a spike of weight w [pA] onto receptor r: I_r ← I_r + w;  v ≥ V_th → spike, v ← V_reset for t_ref
//   an alpha receptor: I_r = w (t/τ_r) e^{1 − t/τ_r} after a spike, from dJ/dt = −J/τ, dI/dt = J − I/τ
//   with J ← J + w e / τ per spike
//
// | parameter     | default | unit |
// |---------------|---------|------|
// | C_pF          | 250     | pF   |
// | tau_m_ms      | 10      | ms   |
// | E_L_mV        | −65     | mV   |
// | V_th_mV       | −50     | mV   |
// | V_reset_mV    | −65     | mV   |
// | t_ref_ms      | 2       | ms   |
// | I_e_pA        | 0       | pA   |
// | bg_rate_hz    | 0       | Hz   |
// | bg_weight_pA  | 0       | pA   |
// | bg_tau_ms     | 0.5     | ms   |
//
// Receptors are exponential or alpha current receptors (no e_rev_mV), each with its own τ. Every step, as
// NEST's update: v advances over dt with the currents at the step's start (exact propagators), the
// currents decay, then this step's arriving weights are added, so a spike with a delay of d steps
// moves v from step d + 1 on. `bg_rate_hz`, `bg_weight_pA` and `bg_tau_ms` give each neuron its
// own Poisson background, a current i_bg of its own that decays with bg_tau_ms, as a NEST
// poisson_generator connected one to one onto a receptor of that τ: a Poisson number of spikes
// per step, drawn from a counter-based stream keyed by (population, neuron, step), so it does not
// depend on the thread count.
#include <cmath>

#include <fmt/format.h>

#include "../param_reader.hpp"
#include "neuron_models.hpp"
#include "neuroloop/core/rng.hpp"

namespace neuroloop::brain {

namespace {

// v's response at the end of one step to a current of 1 pA at its start decaying with τ_s:
// τ_m τ_s / (C (τ_m − τ_s)) (e^{−h/τ_m} − e^{−h/τ_s}), taken to its limit h e^{−h/τ} / C at τ_s = τ_m
double current_to_voltage(double tau_m, double tau_s, double c, double h) {
    if (std::abs(tau_m - tau_s) < 1e-9 * tau_m) return h * std::exp(-h / tau_m) / c;
    return tau_m * tau_s / (c * (tau_m - tau_s)) * (std::exp(-h / tau_m) - std::exp(-h / tau_s));
}

// the same for an alpha current's auxiliary J of 1 pA/ms at the step's start (I = 0 then):
// e^{−h/τ_m} (1 − e^{−a h}(1 + a h)) / (a² C) with a = 1/τ_s − 1/τ_m, h² e^{−h/τ} / (2C) at a = 0
double slope_to_voltage(double tau_m, double tau_s, double c, double h) {
    const double a = 1 / tau_s - 1 / tau_m;
    if (std::abs(a * h) < 1e-6) return h * h * std::exp(-h / tau_m) / (2 * c);
    return std::exp(-h / tau_m) * (1 - std::exp(-a * h) * (1 + a * h)) / (a * a * c);
}

class iaf_psc_exp final : public neuron_model {
public:
    explicit iaf_psc_exp(const model_args& a) : receptors_(a.receptors), key_(a.rng_key) {
        param_reader p(a.spec.params, a.spec.loc);
        const double c = p.get("C_pF", 250, 1e-6);
        const double tau_m = p.get("tau_m_ms", 10, 1e-6);
        e_l_ = p.get("E_L_mV", -65);
        v_th_ = p.get("V_th_mV", -50);
        v_reset_ = p.get("V_reset_mV", -65);
        const double t_ref = p.get("t_ref_ms", 2, 0);
        i_e_ = p.get("I_e_pA", 0);
        const double bg_rate = p.get("bg_rate_hz", 0, 0);
        bg_weight_ = p.get("bg_weight_pA", 0);
        const double bg_tau = p.get("bg_tau_ms", 0.5, 1e-6);
        p.finish();
        for (std::size_t r = 0; r < a.spec.receptors.size(); ++r) {
            const auto& rs = a.spec.receptors[r];
            const bool alpha = rs.kind == receptor_spec::shape::alpha;
            if (rs.e_rev_mV || !(alpha || rs.kind == receptor_spec::shape::exponential))
                throw core::input_error(rs.loc, fmt::format("iaf_psc_exp takes exponential or alpha current receptors; '{}' is not one", rs.name),
                                        "a receptor with tau_ms and no e_rev_mV, of kind exponential or alpha");
            to_v_.push_back(current_to_voltage(tau_m, rs.tau_ms, c, a.dt_ms));
            alpha_.push_back(alpha);
            slope_to_v_.push_back(alpha ? slope_to_voltage(tau_m, rs.tau_ms, c, a.dt_ms) : 0.0);
            slope_to_current_.push_back(a.dt_ms * std::exp(-a.dt_ms / rs.tau_ms));
            kick_.push_back(alpha ? std::exp(1.0) / rs.tau_ms : 1.0);
            any_alpha_ = any_alpha_ || alpha;
        }
        bg_to_v_ = current_to_voltage(tau_m, bg_tau, c, a.dt_ms);
        bg_decay_ = std::exp(-a.dt_ms / bg_tau);
        decay_v_ = std::exp(-a.dt_ms / tau_m);
        dc_to_v_ = tau_m / c * (1 - decay_v_);
        // the background count's distribution function, to where its tail is below a double's resolution
        const double mean = bg_rate * a.dt_ms * 1e-3;
        for (double p0 = std::exp(-mean), f = p0, pk = p0; mean > 0; f += pk) {
            bg_cdf_.push_back(f);
            if (1 - f < 1e-16 || bg_cdf_.size() > 1000) break;
            pk *= mean / static_cast<double>(bg_cdf_.size());
        }
        ref_steps_ = static_cast<std::int32_t>(std::ceil(t_ref / a.dt_ms - 1e-9));
    }

    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {e_l_, 0}; }

    void advance(neuron_block& b) const override {
        if (any_alpha_) return run<0, true>(b);
        switch (receptors_.size()) {  // the usual counts unrolled
            case 1: return run<1>(b);
            case 2: return run<2>(b);
            default: return run<0>(b);
        }
    }

private:
    template <std::size_t FixedR, bool Alpha = false>
    void run(neuron_block& b) const {
        const std::size_t nr = FixedR ? FixedR : receptors_.size();
        double* __restrict v = b.vars[0];
        double* __restrict i_bg = b.vars[1];
        double* __restrict current = b.g;
        double* __restrict slope = b.g_aux;  // an alpha receptor's J [pA/ms]
        double* __restrict in = b.input;
        const double* __restrict i_ext = b.i_ext;
        std::int32_t* __restrict ref = b.refractory;
        std::size_t n = 0;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            double* cur = current + i * nr;
            double* arriving = in + i * nr;
            if (ref[i] > 0) {
                --ref[i];
            } else {
                double dv = (i_e_ + i_ext[i]) * dc_to_v_ + i_bg[i] * bg_to_v_;
                for (std::size_t r = 0; r < nr; ++r) dv += cur[r] * to_v_[r];
                if constexpr (Alpha)
                    for (std::size_t r = 0; r < nr; ++r) dv += slope[i * nr + r] * slope_to_v_[r];
                v[i] = e_l_ + (v[i] - e_l_) * decay_v_ + dv;
            }
            for (std::size_t r = 0; r < nr; ++r) {
                if constexpr (Alpha) {
                    if (alpha_[r]) {  // J feeds I over the step, then the step's spikes kick J
                        double& j = slope[i * nr + r];
                        cur[r] = cur[r] * receptors_.decay[r] + j * slope_to_current_[r];
                        j = j * receptors_.decay[r] + arriving[r] * kick_[r];
                        arriving[r] = 0;
                        continue;
                    }
                }
                cur[r] = cur[r] * receptors_.decay[r] + arriving[r];
                arriving[r] = 0;
            }
            if (!bg_cdf_.empty()) i_bg[i] = i_bg[i] * bg_decay_ + bg_weight_ * background_spikes(i, b.step);
            if (v[i] >= v_th_ && ref[i] == 0) {
                v[i] = v_reset_;
                ref[i] = ref_steps_;
                b.fired[n++] = static_cast<std::uint32_t>(i);
            }
        }
        b.n_fired = n;
    }

    // a Poisson count by inversion of its distribution function, from one counter-based uniform
    double background_spikes(std::size_t i, std::uint64_t step) const {
        const double u = core::counter_uniform(key_, i, step);
        std::size_t k = 0;
        while (k + 1 < bg_cdf_.size() && u > bg_cdf_[k]) ++k;
        return static_cast<double>(k);
    }

    inline static const std::vector<std::string> names_{"v", "i_bg"};
    const receptor_table receptors_;  // a copy: the model outlives moves of the population list
    std::vector<double> to_v_;        // per receptor: v per pA of current at the step's start
    std::vector<double> slope_to_v_, slope_to_current_, kick_;  // per alpha receptor: J's propagators, J per pA of weight
    std::vector<bool> alpha_;
    bool any_alpha_ = false;
    std::vector<double> bg_cdf_;      // P(count ≤ k) of the background per step; empty without one
    std::uint64_t key_;
    double e_l_, v_th_, v_reset_, i_e_, bg_weight_, bg_to_v_, bg_decay_, decay_v_, dc_to_v_;
    std::int32_t ref_steps_;
};

}  // namespace

std::unique_ptr<neuron_model> make_iaf_psc_exp(const model_args& a) { return std::make_unique<iaf_psc_exp>(a); }

}  // namespace neuroloop::brain
