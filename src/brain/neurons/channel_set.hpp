#pragma once
// The declared channels of a membrane, or of each compartment of a neuron: their gate columns,
// their conductances, and a calcium pool for each compartment whose channels carry or sense
// calcium:
//   d[Ca]/dt = I_Ca / (2 F A d) − ([Ca] − rest) / τ,   I_Ca = Σ calcium channels ḡ Π x^p (E − V)
// over a shell of depth d under the membrane area A ([Ca] in µM, I_Ca inward positive, in pA).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "neuroloop/brain/channel.hpp"

namespace neuroloop::brain {

/// What a compartment's calcium pool needs: its shell and its relaxation.
struct calcium_params {
    double area_um2 = 10000, shell_um = 0.1, tau_ms = 80, rest_uM = 0.05;
};

class channel_set {
public:
    /// Places a channel in compartment c at ḡ [nS]; its gates become columns named
    /// <channel>_<gate><suffix>, appended to `names`.
    void place(std::shared_ptr<const channel_table> t, double g_nS, std::size_t c, const std::string& suffix, std::vector<std::string>& names) {
        channels_.push_back({t, g_nS, c, names.size()});
        for (const auto& g : t->gates) names.push_back(t->name + "_" + g.name + suffix);
        current_names_.push_back("i_" + t->name + suffix);
    }
    /// i_<channel><suffix> for each channel, in order of place().
    const std::vector<std::string>& current_names() const { return current_names_; }
    /// The current of channel k [pA, inward +] of neuron i.
    double current_pA(std::size_t k, const double* const* vars, std::size_t i) const {
        const auto& ch = channels_[k];
        return open_nS(ch, vars, i) * (ch.table->e_rev_mV - vars[ch.compartment][i]);
    }
    /// Adds a pool, column ca<suffix>, to compartment c if one of its channels carries or senses
    /// calcium; call after every place().
    void add_pool_if_needed(std::size_t c, const calcium_params& p, const std::string& suffix, std::vector<std::string>& names) {
        bool needed = false;
        for (const auto& ch : channels_) needed |= ch.compartment == c && (ch.table->calcium || ch.table->calcium_gated());
        if (!needed) return;
        constexpr double faraday = 96485.332;  // C/mol
        // 1 pA·ms = 10⁻¹⁵ C into A·d µm³ = A·d·10⁻¹⁵ L: 10⁶ / (2 F A d) µM
        pools_.push_back({c, names.size(), 1e6 / (2 * faraday * p.area_um2 * p.shell_um), p.tau_ms, p.rest_uM});
        names.push_back("ca" + suffix);
    }
    bool empty() const { return channels_.empty(); }

    /// Initial gates (steady state at each compartment's rest) and pools (at rest), in column order.
    void initial(const std::vector<double>& v_rest, std::vector<double>& state) const {
        for (const auto& ch : channels_)
            for (const auto& g : ch.table->gates) {
                double inf, tau;
                g.at(g.of_calcium ? rest_of(ch.compartment) : v_rest[ch.compartment], inf, tau);
                state.push_back(inf);
            }
        for (const auto& p : pools_) state.push_back(p.rest_uM);
    }

    /// Every gate of neuron i exactly over dt_part at the present V (column c for compartment c) and [Ca].
    void step_gates(double* const* vars, std::size_t i, double dt_part) const {
        for (const auto& ch : channels_) {
            std::size_t col = ch.first_column;
            for (const auto& g : ch.table->gates) {
                double inf, tau;
                g.at(g.of_calcium ? vars[pool_column(ch.compartment)][i] : vars[ch.compartment][i], inf, tau);
                vars[col][i] = inf + (vars[col][i] - inf) * std::exp(-dt_part / tau);
                ++col;
            }
        }
    }

    /// Adds each channel's open conductance [nS] to g[c] and times E to ge[c].
    void add_conductances(const double* const* vars, std::size_t i, double* g, double* ge) const {
        for (const auto& ch : channels_) {
            const double open = open_nS(ch, vars, i);
            g[ch.compartment] += open;
            ge[ch.compartment] += open * ch.table->e_rev_mV;
        }
    }

    /// Advances the pools of neuron i over dt with the calcium currents at the present V and gates.
    void step_calcium(double* const* vars, std::size_t i, double dt) const {
        for (const auto& p : pools_) {
            double current = 0;
            for (const auto& ch : channels_)
                if (ch.compartment == p.compartment && ch.table->calcium) current += open_nS(ch, vars, i) * (ch.table->e_rev_mV - vars[p.compartment][i]);
            const double ca_inf = p.rest_uM + p.uM_per_pA_ms * current * p.tau_ms;
            double& ca = vars[p.column][i];
            ca = std::max(0.0, ca_inf + (ca - ca_inf) * std::exp(-dt / p.tau_ms));
        }
    }

private:
    struct placed {
        std::shared_ptr<const channel_table> table;
        double g_nS;
        std::size_t compartment, first_column;
    };
    struct pool {
        std::size_t compartment, column;
        double uM_per_pA_ms, tau_ms, rest_uM;
    };
    static double open_nS(const placed& ch, const double* const* vars, std::size_t i) {
        double open = ch.g_nS;
        std::size_t col = ch.first_column;
        for (const auto& gate : ch.table->gates) {
            for (int k = 0; k < gate.power; ++k) open *= vars[col][i];
            ++col;
        }
        return open;
    }
    std::size_t pool_column(std::size_t c) const {
        for (const auto& p : pools_)
            if (p.compartment == c) return p.column;
        return 0;  // unreachable: a calcium-gated channel always has its pool
    }
    double rest_of(std::size_t c) const {
        for (const auto& p : pools_)
            if (p.compartment == c) return p.rest_uM;
        return 0;
    }
    std::vector<placed> channels_;
    std::vector<pool> pools_;
    std::vector<std::string> current_names_;
};

}  // namespace neuroloop::brain
