// Nengo's LIF neuron, the unit of NEF ensembles: a normalised membrane (threshold 1, reset 0)
// driven by a dimensionless current J = bias + encoded input + Σ current receptors,
//
//   τ_rc dv/dt = J − v,   spike when v > 1, then refractory for τ_ref,
//
// integrated exactly at frozen J, with the spike time found inside the step and the refractory
// period counted from it, as Nengo does, so rates match the analytic LIF rate at any dt. τ_rc,
// τ_ref and the biases come from the population's ensemble (brain file key `ensembles:`).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "model_support.hpp"
#include "neuron_models.hpp"
#include "neuroloop/brain/nef.hpp"

namespace neuroloop::brain {

namespace {

class nef_lif final : public neuron_model {
public:
    explicit nef_lif(const model_args& a) : receptors_(a.receptors), dt_(a.dt_ms) {
        if (!a.ensemble)
            throw core::input_error(a.spec.model_loc, fmt::format("population '{}': nef_lif neurons belong to an ensemble", a.spec.name),
                                    "the ensemble declared under `ensembles:`");
        tau_rc_ = a.ensemble->tau_rc_ms;
        tau_ref_ = a.ensemble->tau_ref_ms;
        bias_.assign(a.ensemble->bias.data(), a.ensemble->bias.data() + a.ensemble->bias.size());
        for (const bool c : receptors_.conductance)
            if (c) throw core::input_error(a.spec.loc, "an ensemble takes current receptors only", "receptors without e_rev_mV");
    }
    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override { return {0, 0}; }

    void advance(neuron_block& b) const override {
        double* v = b.vars[0];
        double* ref = b.vars[1];
        b.n_fired = 0;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            const double j = bias_[i] + b.i_ext[i] + step_conductances(receptors_, b.g, b.g_aux, b.input, i).second;
            ref[i] -= dt_;
            const double active = std::clamp(dt_ - ref[i], 0.0, dt_);  // part of the step out of refractoriness
            v[i] -= (j - v[i]) * std::expm1(-active / tau_rc_);
            if (v[i] > 1) {
                const double t_spike = dt_ + tau_rc_ * std::log1p(-(v[i] - 1) / (j - 1));  // crossing time within the step
                v[i] = 0;
                ref[i] = tau_ref_ + t_spike;
                b.fired[b.n_fired++] = static_cast<std::uint32_t>(i);
            } else if (v[i] < 0) {
                v[i] = 0;
            }
        }
    }

private:
    inline static const std::vector<std::string> names_{"v", "refractory_ms"};
    const receptor_table receptors_;
    std::vector<double> bias_;
    double dt_, tau_rc_ = 20, tau_ref_ = 2;
};

}  // namespace

std::unique_ptr<neuron_model> make_nef_lif(const model_args& a) { return std::make_unique<nef_lif>(a); }

}  // namespace neuroloop::brain
