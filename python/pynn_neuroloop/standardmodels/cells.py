"""PyNN's standard cell types as this engine's neuron models.

Each type keeps PyNN's names and units as its native parameters (identity translations); `engine`
turns one set of values into the engine population's model, parameters and receptors, in the
engine's units (pF, nS, pA), and `state` names each PyNN state variable's engine column with the
factor from the engine's unit to PyNN's. The receptors are called as PyNN's receptor types, so a
projection's receptor_type names its engine receptor directly.
"""

import math

from pyNN import errors
from pyNN.standardmodels import cells
from ..simulator import state
from . import AsPyNN, unavailable




def _conductances(p, kind):
    return [{"name": "excitatory", "kind": kind, "tau_ms": p["tau_syn_E"], "e_rev_mV": p["e_rev_E"]},
            {"name": "inhibitory", "kind": kind, "tau_ms": p["tau_syn_I"], "e_rev_mV": p["e_rev_I"]}]


def _currents(p, kind):
    return [{"name": "excitatory", "kind": kind, "tau_ms": p["tau_syn_E"]},
            {"name": "inhibitory", "kind": kind, "tau_ms": p["tau_syn_I"]}]


_LIF_STATE = {"v": ("v", 1.0)}
_COND_STATE = {"v": ("v", 1.0), "gsyn_exc": ("g_excitatory", 1e-3), "gsyn_inh": ("g_inhibitory", 1e-3)}


def _refractory(p):
    # NEURON and NEST stamp a spike at the end of the step that crosses threshold and hold the
    # membrane from there; lif_cond holds from the step's start: one step more matches them
    return p["tau_refrac"] + state.dt


class _StampedAtStepEnd:
    """Its spikes are reported at the end of the step that crossed threshold, as NEURON's are."""
    spike_delay_steps = 1


def _lif_cond(p, kind):
    c_pF = p["cm"] * 1e3
    return {"model": "lif_cond", "integrator": "exponential_euler",
            "params": {"C_pF": c_pF, "g_L_nS": c_pF / p["tau_m"], "E_L_mV": p["v_rest"], "V_th_mV": p["v_thresh"],
                       "V_reset_mV": p["v_reset"], "t_ref_ms": _refractory(p)},
            "receptors": _conductances(p, kind)}


class IF_cond_exp(AsPyNN, _StampedAtStepEnd, cells.IF_cond_exp):
    state = _COND_STATE

    def engine(self, p):
        return _lif_cond(p, "exponential")


class IF_cond_alpha(AsPyNN, _StampedAtStepEnd, cells.IF_cond_alpha):
    state = _COND_STATE

    def engine(self, p):
        return _lif_cond(p, "alpha")


class IF_facets_hardware1(AsPyNN, _StampedAtStepEnd, cells.IF_facets_hardware1):
    state = _COND_STATE

    def engine(self, p):
        # fixed by the hardware: 0.2 nF and exponential synapses of 20 ms, PyNN's own description
        q = dict(p, cm=0.2, tau_m=0.2 / (p["g_leak"] * 1e-3), v_reset=p["v_reset"], v_thresh=p["v_thresh"],
                 tau_refrac=1.0, tau_syn_E=20.0, tau_syn_I=20.0)
        return _lif_cond(q, "exponential")


def _iaf_psc(p, kind):
    # NEST's exact integration of the same equations (iaf_psc_exp, iaf_psc_alpha)
    return {"model": "iaf_psc_exp",
            "params": {"C_pF": p["cm"] * 1e3, "tau_m_ms": p["tau_m"], "E_L_mV": p["v_rest"], "V_th_mV": p["v_thresh"],
                       "V_reset_mV": p["v_reset"], "t_ref_ms": p["tau_refrac"]},
            "receptors": _currents(p, kind)}


class IF_curr_exp(AsPyNN, _StampedAtStepEnd, cells.IF_curr_exp):
    state = _LIF_STATE

    def engine(self, p):
        return _iaf_psc(p, "exponential")


class IF_curr_alpha(AsPyNN, _StampedAtStepEnd, cells.IF_curr_alpha):
    state = _LIF_STATE

    def engine(self, p):
        return _iaf_psc(p, "alpha")


def _adex(p, kind):
    c_pF = p["cm"] * 1e3
    return {"model": "adex", "integrator": "rk2",
            "params": {"C_pF": c_pF, "g_L_nS": c_pF / p["tau_m"], "E_L_mV": p["v_rest"], "V_T_mV": p["v_thresh"],
                       "Delta_T_mV": p["delta_T"], "tau_w_ms": p["tau_w"], "a_nS": p["a"], "b_nA": p["b"],
                       "V_reset_mV": p["v_reset"], "V_cut_mV": p["v_spike"], "t_ref_ms": p["tau_refrac"]},
            "receptors": _conductances(p, kind)}


_ADEX_STATE = dict(_COND_STATE, w=("w", 1e-3))


class EIF_cond_exp_isfa_ista(AsPyNN, cells.EIF_cond_exp_isfa_ista):
    state = _ADEX_STATE

    def engine(self, p):
        return _adex(p, "exponential")


class EIF_cond_alpha_isfa_ista(AsPyNN, cells.EIF_cond_alpha_isfa_ista):
    state = _ADEX_STATE

    def engine(self, p):
        return _adex(p, "alpha")


class HH_cond_exp(AsPyNN, _StampedAtStepEnd, cells.HH_cond_exp):
    state = dict(_COND_STATE, m=("m", 1.0), h=("h", 1.0), n=("n", 1.0))
    # PyNN declares h = 1, but NEURON's and NEST's models start every gate at 0 ("for
    # compatibility with NEST", pyNN's hh_traub.mod): so does this backend, unless initialised
    default_initial_values = dict(cells.HH_cond_exp.default_initial_values, h=0.0)
    area_um2 = 20000.0  # the totals PyNN gives, as densities over this membrane

    def engine(self, p):
        per_area = 1e-3 / (self.area_um2 * 1e-8)  # µS or nF over the area → mS/cm² or µF/cm²
        return {"model": "traub_miles", "integrator": "crank_nicolson",
                "params": {"area_um2": self.area_um2, "C_uF_cm2": p["cm"] * per_area, "gNa_mS_cm2": p["gbar_Na"] * per_area,
                           "gK_mS_cm2": p["gbar_K"] * per_area, "gL_mS_cm2": p["g_leak"] * per_area, "ENa_mV": p["e_rev_Na"],
                           "EK_mV": p["e_rev_K"], "EL_mV": p["e_rev_leak"], "VT_mV": p["v_offset"], "V_th_mV": 10.0},
                "receptors": _conductances(p, "exponential")}


class Izhikevich(AsPyNN, _StampedAtStepEnd, cells.Izhikevich):
    state = {"v": ("v", 1.0), "u": ("u", 1.0)}
    # PyNN's cell is 1 pF: 1 nA is I = 1000 mV/ms, where the engine counts 1 nA as I = 1
    current_scale = 1000.0
    synapse_tau_ms = 0.1

    @property
    def weight_scale(self):
        """A weight is a jump of v [mV], as in PyNN's model; here a fast current receptor whose
        steps' currents, each held over its step, sum to that jump (1 pA is 0.001 mV/ms)."""
        return 1000.0 * (1 - math.exp(-state.dt / self.synapse_tau_ms)) / state.dt

    def engine(self, p):
        return {"model": "izhikevich", "integrator": "rk2",
                "params": {"a": p["a"], "b": p["b"], "c_mV": p["c"], "d": p["d"], "v_peak_mV": 30.0},
                "receptors": [{"name": "excitatory", "kind": "exponential", "tau_ms": self.synapse_tau_ms},
                              {"name": "inhibitory", "kind": "exponential", "tau_ms": self.synapse_tau_ms}]}


class SpikeSourcePoisson(AsPyNN, cells.SpikeSourcePoisson):
    state = {}

    def engine(self, p):
        return {"model": "poisson", "params": {"rate_hz": 0.0}}


class SpikeSourcePoissonRefractory(AsPyNN, cells.SpikeSourcePoissonRefractory):
    state = {}

    def engine(self, p):
        return {"model": "poisson", "params": {"rate_hz": 0.0, "dead_time_ms": p["tau_refrac"]}}


class SpikeSourceGamma(AsPyNN, cells.SpikeSourceGamma):
    state = {}
    rate_parameter = "beta"  # the events' rate; every alpha-th is a spike

    def engine(self, p):
        if p["alpha"] != int(p["alpha"]) or p["alpha"] < 1:
            raise errors.InvalidParameterValueError(
                f"pyNN.neuroloop's gamma sources take a whole shape alpha (got {p['alpha']}): every alpha-th "
                "event of a Poisson process of rate beta is a spike")
        return {"model": "poisson", "params": {"rate_hz": 0.0, "gamma_order": int(p["alpha"])}}




IF_curr_delta = unavailable(cells.IF_curr_delta, "the engine's synapses are exponential, alpha or dual-exponential kernels, "
                             "not voltage jumps")
IF_cond_exp_gsfa_grr = unavailable(cells.IF_cond_exp_gsfa_grr, "the engine has no model with spike-frequency adaptation "
                                    "and relative-refractory conductances")
GIF_cond_exp = unavailable(cells.GIF_cond_exp, "the engine has no generalised integrate-and-fire model (spike-triggered "
                            "current, moving threshold, escape noise)")
SpikeSourceInhGamma = unavailable(cells.SpikeSourceInhGamma, "the engine's sources have no time-varying gamma shape")


class SpikeSourceArray(AsPyNN, cells.SpikeSourceArray):
    state = {}

    def engine(self, p):
        return {"model": "spike_generator"}
