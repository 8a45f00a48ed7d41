"""PyNN's current sources as the engine's step stimuli.

A source keeps its parameters here; when the network is compiled it becomes one or more `step`
stimuli on each population it is injected into, one per run of consecutive cells (an engine
stimulus covers a range of neurons). A StepCurrentSource is a step per interval; a DCSource one.
"""

import numpy as np
from pyNN import errors
from pyNN.parameters import ParameterSpace
from pyNN.standardmodels import electrodes, build_translations
from ..simulator import state


class _CurrentSource:
    def __init__(self, **parameters):
        object.__setattr__(self, "_values", {})
        object.__setattr__(self, "_targets", [])
        super().__init__(**parameters)
        self.parameter_space.shape = (1,)
        self.parameter_space.evaluate(simplify=True)
        self._values.update(self.parameter_space.items())
        state.current_sources.append(self)

    def set_native_parameters(self, parameters):
        parameters.evaluate(simplify=True)
        state.changed(f"changing a {type(self).__name__}")
        for name, value in parameters.items():
            self._values[name] = value.value if hasattr(value, "value") else value
        self._check()

    def get_native_parameters(self):
        return ParameterSpace(dict(self._values), self.get_schema(), shape=(1,))

    def _check(self):
        pass

    def _value(self, name):
        value = self._values.get(name, self.default_parameters[name])
        if isinstance(value, np.ndarray) and value.size == 1:
            value = value.flat[0]
        return getattr(value, "value", value)

    def inject_into(self, cells):
        state.changed("injecting a current")
        self._targets.extend(cells)

    def steps(self):
        """(start_ms, stop_ms, amplitude_nA) of the source's constant pieces."""
        raise NotImplementedError

    def _round(self, t):
        return float(np.rint(t / state.dt) * state.dt)


class DCSource(_CurrentSource, electrodes.DCSource):
    __doc__ = electrodes.DCSource.__doc__
    translations = build_translations(("amplitude", "amplitude"), ("start", "start"), ("stop", "stop"))

    def steps(self):
        return [(self._round(self._value("start")), self._round(self._value("stop")), float(self._value("amplitude")))]


class StepCurrentSource(_CurrentSource, electrodes.StepCurrentSource):
    __doc__ = electrodes.StepCurrentSource.__doc__
    translations = build_translations(("amplitudes", "amplitudes"), ("times", "times"))

    def _check(self):
        times = np.asarray(self._value("times"), dtype=float)
        amplitudes = np.asarray(self._value("amplitudes"), dtype=float)
        if times.size != amplitudes.size:
            raise ValueError("times and amplitudes must be of the same size")
        if np.any(times < 0) or np.any(np.diff(times) <= 0):
            raise ValueError("Step current cannot accept negative timestamps and times must be increasing")

    def steps(self):
        times = [self._round(t) for t in np.asarray(self._value("times"), dtype=float)]
        amplitudes = list(np.asarray(self._value("amplitudes"), dtype=float))
        # NEURON's convention: a time rounded onto the previous one's step replaces it
        pieces = {}
        for t, a in zip(times, amplitudes):
            pieces[t] = a
        starts = sorted(pieces)
        return [(t, starts[k + 1] if k + 1 < len(starts) else 1e300, pieces[t]) for k, t in enumerate(starts)]


def _unavailable(cls, why):
    class Unavailable(cls):
        __doc__ = cls.__doc__

        def __init__(self, *args, **kwargs):
            raise errors.NoModelAvailableError(f"{cls.__name__} is not available in pyNN.neuroloop: {why}")
    Unavailable.__name__ = cls.__name__
    return Unavailable


ACSource = _unavailable(electrodes.ACSource, "the engine's stimuli are steps and pulse trains")
NoisyCurrentSource = _unavailable(electrodes.NoisyCurrentSource, "the engine's stimuli are steps and pulse trains")
