// Compartmental integrate-and-fire neurons as in the NeoCortical Simulator: a tree of
// compartments, each a membrane with leak, declared channels and its own synapses, coupled to
// its parent by a forward conductance (current into the child, g_f (V_parent − V)) and a
// reverse one (current into the parent, g_r (V_child − V_parent)). The first compartment, the
// soma, fires at V_th_mV, is reset to V_reset_mV and held there for t_ref_ms.
//
//   C_c dV_c/dt = g_L,c (E_L,c − V_c) + Σ_ch ḡ Π x^p (E_ch − V_c) + Σ_r g_r (E_r − V_c) + I_c
//                 + g_f,c (V_parent − V_c) + Σ_children g_r,k (V_k − V_c)
//
// | compartment key | default | unit   |           | population params | default | unit |
// |-----------------|---------|--------|           |-------------------|---------|------|
// | C_pF            | 200     | pF     |           | V_th_mV           | −50     | mV   |
// | g_L_nS          | 10      | nS     |           | V_reset_mV        | −60     | mV   |
// | E_L_mV          | −65     | mV     |           | t_ref_ms          | 2       | ms   |
// | area_um2        | 10000   | µm²    |  (for channel densities in mS/cm²)
// | g_forward_nS    | 10      | nS     |  (children only)
// | g_reverse_nS    | 10      | nS     |  (children only)
// | ca_tau_ms, ca_rest_uM, ca_shell_um | 80, 0.05, 0.1 | | (its calcium pool, channel_set.hpp)
//
// Each step, as the `hh` model's crank_nicolson: every gate exactly over dt/2 at V_n, then all
// voltages at once, implicitly — the coupled system is a tree, solved exactly in O(n) by
// eliminating from the leaves (Hines), so coupling is stable at any dt — then the gates over
// dt/2 at V_{n+1}. Injected current goes into the soma. Integrators for the voltages:
//   crank_nicolson  second order (the default); a coupling far stiffer than C/dt rings, damped slowly
//   backward_euler  first order, damps every stiff mode at once (NEURON's default)
#include <algorithm>
#include <cmath>

#include "../param_reader.hpp"
#include "channel_set.hpp"
#include "model_support.hpp"
#include "neuron_models.hpp"

namespace neuroloop::brain {

namespace {

constexpr std::size_t max_compartments = 32;

class compartmental final : public neuron_model {
public:
    explicit compartmental(const model_args& a) : receptors_(a.receptors), dt_(a.dt_ms) {
        const auto& cs = a.spec.compartments;
        if (cs.empty()) throw core::input_error(a.spec.loc, "a compartmental population needs `compartments:`", "a list: the soma first, then each child after its parent");
        if (cs.size() > max_compartments)
            throw core::input_error(cs[max_compartments].loc, fmt::format("{} compartments", cs.size()), fmt::format("at most {}", max_compartments));
        std::vector<std::string> known;
        for (std::size_t c = 0; c < cs.size(); ++c) {
            compartment k;
            k.parent = -1;
            if (c == 0 && !cs[0].parent.empty())
                throw core::input_error(cs[0].parent_loc, "the first compartment is the soma and has no parent", "no parent key");
            if (c > 0) {
                const auto it = std::find(known.begin(), known.end(), cs[c].parent);
                if (it == known.end())
                    throw core::input_error(cs[c].parent.empty() ? cs[c].loc : cs[c].parent_loc,
                                            fmt::format("compartment '{}': no earlier compartment '{}'{}", cs[c].name, cs[c].parent,
                                                        core::did_you_mean(cs[c].parent, known)),
                                            "the parent, listed before its children: " + core::one_of(known));
                k.parent = static_cast<int>(it - known.begin());
            }
            if (std::find(known.begin(), known.end(), cs[c].name) != known.end())
                throw core::input_error(cs[c].loc, fmt::format("compartment '{}' is defined twice", cs[c].name), "unique compartment names");
            param_reader p(cs[c].params, cs[c].loc);
            k.c_pF = p.get("C_pF", 200, 1e-9);
            k.g_l = p.get("g_L_nS", 10, 0);
            k.e_l = p.get("E_L_mV", -65);
            k.area_cm2 = p.get("area_um2", 10000, 1e-6) * 1e-8;
            if (c > 0) k.g_fwd = p.get("g_forward_nS", 10, 0), k.g_rev = p.get("g_reverse_nS", 10, 0);
            k.calcium = {k.area_cm2 * 1e8, p.get("ca_shell_um", 0.1, 1e-6), p.get("ca_tau_ms", 80, 1e-6), p.get("ca_rest_uM", 0.05, 0)};
            p.finish();
            known.push_back(cs[c].name);
            comps_.push_back(k);
        }
        const auto where = [&](const std::string& name, const source_loc& loc) {
            if (name.empty()) return std::size_t{0};
            const auto it = std::find(known.begin(), known.end(), name);
            if (it == known.end())
                throw core::input_error(loc, fmt::format("no compartment '{}'{}", name, core::did_you_mean(name, known)), "one of " + core::one_of(known));
            return static_cast<std::size_t>(it - known.begin());
        };
        for (std::size_t r = 0; r < receptors_.size(); ++r) receptor_at_.push_back(where(receptors_.compartment[r], a.spec.receptors[r].loc));
        for (std::size_t c = 0; c < comps_.size(); ++c) names_.push_back(c == 0 ? "v" : "v_" + known[c]);
        const auto suffix = [&](std::size_t c) { return c == 0 ? std::string() : "_" + known[c]; };
        for (const auto& ch : a.channels) {
            const std::size_t c = where(ch.compartment, ch.loc);
            channels_.place(ch.table, ch.g_mS_cm2 * comps_[c].area_cm2 * 1e6, c, suffix(c), names_);
        }
        for (std::size_t c = 0; c < comps_.size(); ++c) channels_.add_pool_if_needed(c, comps_[c].calcium, suffix(c), names_);
        param_reader p(a.spec.params, a.spec.loc);
        v_th_ = p.get("V_th_mV", -50);
        v_reset_ = p.get("V_reset_mV", -60);
        ref_steps_ = static_cast<std::int32_t>(std::llround(p.get("t_ref_ms", 2, 0) / dt_));
        p.finish();
        theta_ = pick_integrator(a.spec, {{"crank_nicolson", 0.5}, {"backward_euler", 1.0}}, 0.5);
    }

    const std::vector<std::string>& state_names() const override { return names_; }
    std::vector<double> default_state() const override {
        std::vector<double> s;
        for (const auto& c : comps_) s.push_back(c.e_l);
        const std::vector<double> rest = s;
        channels_.initial(rest, s);
        return s;
    }
    bool takes_channels() const override { return true; }
    const std::vector<std::string>& current_names() const override { return channels_.current_names(); }
    double current(std::size_t k, const double* const* vars, std::size_t i) const override { return channels_.current_pA(k, vars, i); }

    void advance(neuron_block& b) const override {
        const std::size_t n = comps_.size();
        double g_syn[max_compartments], drive[max_compartments], v0[max_compartments];
        std::size_t fired = 0;
        for (std::size_t i = b.begin; i < b.end; ++i) {
            std::fill_n(g_syn, n, 0.0), std::fill_n(drive, n, 0.0);
            for (std::size_t r = 0; r < receptors_.size(); ++r) {
                const double gr = step_receptor(receptors_, b.g, b.g_aux, b.input, i, r);
                const std::size_t c = receptor_at_[r];
                if (receptors_.conductance[r]) g_syn[c] += gr, drive[c] += gr * receptors_.e_rev_mV[r];
                else drive[c] += gr;
            }
            drive[0] += b.i_ext[i];
            for (std::size_t c = 0; c < n; ++c) v0[c] = b.vars[c][i];
            channels_.step_gates(b.vars, i, dt_ / 2);
            solve_voltages(b.vars, i, g_syn, drive, v0);
            channels_.step_gates(b.vars, i, dt_ / 2);
            channels_.step_calcium(b.vars, i, dt_);
            double& soma = b.vars[0][i];
            if (b.refractory[i] > 0) {
                --b.refractory[i];
                soma = v_reset_;
            } else if (soma >= v_th_) {
                soma = v_reset_;
                b.refractory[i] = ref_steps_;
                b.fired[fired++] = static_cast<std::uint32_t>(i);
            }
        }
        b.n_fired = fired;
    }

private:
    struct compartment {
        int parent;
        double c_pF, g_l, e_l, area_cm2, g_fwd = 0, g_rev = 0;
        calcium_params calcium;
    };

    // all compartments at the present gates: (C/dt + θG) V1 = (C/dt − (1 − θ)G) V0 + I, G the
    // membrane conductances on the diagonal plus the couplings, θ ½ (Crank–Nicolson) or 1
    // (backward Euler); solved by Hines elimination
    void solve_voltages(double* const* vars, std::size_t i, const double* g_syn, const double* drive, const double* v0) const {
        const std::size_t n = comps_.size();
        double g[max_compartments], ge[max_compartments];  // membrane conductance and Σ g·E + I per compartment
        for (std::size_t c = 0; c < n; ++c) g[c] = comps_[c].g_l + g_syn[c], ge[c] = comps_[c].g_l * comps_[c].e_l + drive[c];
        channels_.add_conductances(vars, i, g, ge);
        // row c: diag d[c], to its parent u[c], and the parent's row to c: l[c]
        double d[max_compartments], u[max_compartments], l[max_compartments], rhs[max_compartments];
        for (std::size_t c = 0; c < n; ++c) {
            const double k = comps_[c].c_pF / dt_;
            d[c] = k + theta_ * g[c];
            rhs[c] = (k - (1 - theta_) * g[c]) * v0[c] + ge[c];
            u[c] = l[c] = 0;
        }
        for (std::size_t c = 1; c < n; ++c) {
            const auto p = static_cast<std::size_t>(comps_[c].parent);
            const double gf = comps_[c].g_fwd, gr = comps_[c].g_rev;
            d[c] += theta_ * gf, u[c] = -theta_ * gf, rhs[c] += (1 - theta_) * gf * (v0[p] - v0[c]);
            d[p] += theta_ * gr, l[c] = -theta_ * gr, rhs[p] += (1 - theta_) * gr * (v0[c] - v0[p]);
        }
        for (std::size_t c = n - 1; c >= 1; --c) {  // children follow their parents: leaves first
            const auto p = static_cast<std::size_t>(comps_[c].parent);
            const double f = l[c] / d[c];
            d[p] -= f * u[c];
            rhs[p] -= f * rhs[c];
        }
        vars[0][i] = rhs[0] / d[0];
        for (std::size_t c = 1; c < n; ++c) vars[c][i] = (rhs[c] - u[c] * vars[static_cast<std::size_t>(comps_[c].parent)][i]) / d[c];
    }

    std::vector<compartment> comps_;
    channel_set channels_;
    std::vector<std::size_t> receptor_at_;
    std::vector<std::string> names_;
    const receptor_table receptors_;  // a copy: the model outlives moves of the population list
    double dt_, v_th_ = -50, v_reset_ = -60, theta_ = 0.5;
    std::int32_t ref_steps_ = 0;
};

}  // namespace

std::unique_ptr<neuron_model> make_compartmental(const model_args& a) { return std::make_unique<compartmental>(a); }

}  // namespace neuroloop::brain
