"""PyNN's synapse types as the engine's projection options: static weights, Tsodyks–Markram
short-term plasticity (the projection's short_term block) and pair-based STDP with additive or
multiplicative weight dependence (its stdp block)."""

from pyNN.standardmodels import synapses, build_translations
from ..simulator import state
from . import AsPyNN, unavailable


class _MinimumDelay:
    def _get_minimum_delay(self):
        return state.dt if state._min_delay == "auto" else state.min_delay




class StaticSynapse(AsPyNN, _MinimumDelay, synapses.StaticSynapse):

    def engine(self, p):
        return {}


class TsodyksMarkramSynapse(AsPyNN, _MinimumDelay, synapses.TsodyksMarkramSynapse):

    def engine(self, p):
        return {"short_term": {"U": p["U"], "tau_rec_ms": p["tau_rec"], "tau_facil_ms": p["tau_facil"]}}


class AdditiveWeightDependence(AsPyNN, synapses.AdditiveWeightDependence):
    rule = "additive"


class MultiplicativeWeightDependence(AsPyNN, synapses.MultiplicativeWeightDependence):
    rule = "multiplicative"


class SpikePairRule(AsPyNN, synapses.SpikePairRule):
    pass  # its parameters are the engine's stdp block's, read by STDPMechanism.engine


class STDPMechanism(_MinimumDelay, synapses.STDPMechanism):
    __doc__ = synapses.STDPMechanism.__doc__
    base_translations = build_translations(("weight", "weight"), ("delay", "delay"), ("dendritic_delay_fraction", "dendritic_delay_fraction"))

    def engine(self, p):
        # the engine's rule scales A± by w_max (additive) as PyNN's does; weights in nS or pA
        return {"stdp": {"rule": self.weight_dependence.rule, "a_plus": p["A_plus"], "a_minus": p["A_minus"],
                         "tau_plus_ms": p["tau_plus"], "tau_minus_ms": p["tau_minus"],
                         "w_min": p["w_min"], "w_max": p["w_max"]}}




_STOCHASTIC = "the engine's stochastic synapses release with a fixed probability (SimpleStochasticSynapse), without vesicle depletion or quanta"
StochasticTsodyksMarkramSynapse = unavailable(synapses.StochasticTsodyksMarkramSynapse, _STOCHASTIC)
MultiQuantalSynapse = unavailable(synapses.MultiQuantalSynapse, _STOCHASTIC)
ElectricalSynapse = unavailable(synapses.ElectricalSynapse, "the engine has no gap junctions")
Vogels2011Rule = unavailable(synapses.Vogels2011Rule, "the engine's STDP is the pair rule of brains/README.md")
GutigWeightDependence = unavailable(synapses.GutigWeightDependence, "the engine's STDP weight dependence is additive or multiplicative")
AdditivePotentiationMultiplicativeDepression = unavailable(
    synapses.AdditivePotentiationMultiplicativeDepression, "the engine's STDP weight dependence is additive or multiplicative")


class SimpleStochasticSynapse(AsPyNN, _MinimumDelay, synapses.SimpleStochasticSynapse):

    def engine(self, p):
        return {"release_probability": p["p"]}
