"""native_cell_type(NAME): one of the engine's own neuron models (brains/README.md, "Neuron
models"; `neuroloop info NAME`) as a PyNN cell type. Its parameters are the engine's, in the
engine's units (the unit is each name's suffix); two exponential conductance receptors,
`excitatory` and `inhibitory`, take PyNN's weights in µS (`tau_syn_E`, `tau_syn_I` [ms],
`e_rev_E`, `e_rev_I` [mV]). Its state variables can be initialised and recorded by their
engine names, in the engine's units."""

from pyNN import errors
from pyNN.models import BaseCellType
from pyNN.standardmodels import build_translations

RECEPTORS = {"tau_syn_E": 5.0, "tau_syn_I": 5.0, "e_rev_E": 0.0, "e_rev_I": -70.0}


def native_cell_type(model):
    from neuroloop import _neuroloop
    info = _neuroloop.model_info(model)
    if info is None:
        raise errors.NoModelAvailableError(f"the engine has no neuron model '{model}' (neuroloop info lists them)")
    parameters, state_values, needs = info
    if needs:
        raise errors.NoModelAvailableError(f"'{model}' needs more than parameters to be built ({needs})")
    own = dict(parameters)
    is_source = model in ("poisson", "spike_generator")

    class NativeCellType(BaseCellType):
        __doc__ = f"The engine's `{model}` neuron model."
        default_parameters = dict(own, **({} if is_source else RECEPTORS))
        default_initial_values = dict(state_values)
        recordable = ["spikes"] + [name for name, _value in state_values]
        receptor_types = () if is_source else ("excitatory", "inhibitory")
        conductance_based = True
        injectable = not is_source
        units = {name: "dimensionless" for name, _value in state_values}
        state = {name: (name, 1.0) for name, _value in state_values}
        translations = build_translations(*[(n, n) for n in default_parameters])

        def engine(self, p):
            entry = {"model": model, "params": {n: p[n] for n in own}}
            if not is_source:
                entry["receptors"] = [
                    {"name": "excitatory", "tau_ms": p["tau_syn_E"], "e_rev_mV": p["e_rev_E"]},
                    {"name": "inhibitory", "tau_ms": p["tau_syn_I"], "e_rev_mV": p["e_rev_I"]}]
            return entry

        @property
        def native_parameters(self):
            return self.parameter_space

    NativeCellType.__name__ = f"native_{model}"
    return NativeCellType
