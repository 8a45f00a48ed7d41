"""PyNN's current sources as the engine's step stimuli.

A source keeps its parameters here; when the network is compiled it becomes one or more `step`
stimuli on each population it is injected into, one per run of consecutive cells (an engine
stimulus covers a range of neurons). A StepCurrentSource is a step per interval; a DCSource one.
"""

import numpy as np
from pyNN.parameters import ParameterSpace
from pyNN.standardmodels import electrodes
from ..simulator import state
from . import AsPyNN


class _CurrentSource:
    def __init__(self, **parameters):
        object.__setattr__(self, "_values", {})
        object.__setattr__(self, "_targets", [])
        super().__init__(**parameters)
        self.parameter_space.shape = (1,)
        self.parameter_space.evaluate(simplify=True)
        self._store(self.parameter_space.items())
        state.current_sources.append(self)

    def _store(self, items):
        for name, value in items:
            value = value.value if hasattr(value, "value") and not isinstance(value, np.ndarray) else value
            if isinstance(value, np.ndarray) and value.size == 1 and value.dtype == object:
                value = value.flat[0]
            self._values[name] = getattr(value, "value", value) if not np.isscalar(value) else value
        self._normalise()
        for name, value in self._values.items():  # read back as attributes, as on NEURON
            object.__setattr__(self, name, value)

    def set_native_parameters(self, parameters):
        parameters.evaluate(simplify=True)
        self._store(parameters.items())
        state.changed(f"changing a {type(self).__name__}")

    def get_native_parameters(self):
        return ParameterSpace(dict(self._values), self.get_schema(), shape=(1,))

    def _normalise(self):
        pass

    def _value(self, name):
        value = self._values.get(name, self.default_parameters[name])
        value = getattr(value, "value", value)
        return value.flat[0] if isinstance(value, np.ndarray) and value.size == 1 and value.dtype != object else value

    def inject_into(self, cells):
        if any(not cell.celltype.injectable for cell in cells):
            raise TypeError("Can't inject current into a spike source.")
        state.changed("injecting a current")
        self._targets.extend(cells)

    def pieces(self):
        """The source as engine stimuli (kind and its keys, start_ms, stop_ms), without targets."""
        raise NotImplementedError

    def record(self):
        self._recorded = True

    def _get_data(self):
        """(t [ms], current [nA]) at every step so far, the current the step's start sees (PyNN's
        convention: a source switched on at t acts on the cell from the next step)."""
        n = state.step + 1
        t = np.arange(n) * state.dt
        current = np.zeros(n)
        if state.trial is not None:
            for name in state.compiled.source_stimuli.get(id(self), []):
                current += state.trial._core.stimulus_current(name, 0, n)
        return t, current

    def _round(self, t):
        return float(np.rint(t / state.dt) * state.dt)


class DCSource(AsPyNN, _CurrentSource, electrodes.DCSource):

    def pieces(self):
        return [{"kind": "step", "amplitude_nA": float(self._value("amplitude")),
                 "start_ms": self._round(self._value("start")), "stop_ms": self._round(self._value("stop"))}]


class StepCurrentSource(AsPyNN, _CurrentSource, electrodes.StepCurrentSource):

    def _normalise(self):
        times = np.asarray(self._value("times"), dtype=float).reshape(-1)
        amplitudes = np.asarray(self._value("amplitudes"), dtype=float).reshape(-1)
        if times.size != amplitudes.size:
            raise ValueError("times and amplitudes must be of the same size")
        if np.any(times < 0) or np.any(np.diff(times) <= 0):
            raise ValueError("Step current cannot accept negative timestamps and times must be increasing")
        # onto the time grid; a time rounded onto the previous one's step replaces it (NEURON's way)
        grid = np.rint(times / state.dt) * state.dt
        keep = np.append(np.diff(grid) > 1e-9, True) if grid.size else np.zeros(0, dtype=bool)
        self._values["times"], self._values["amplitudes"] = grid[keep], amplitudes[keep]

    def pieces(self):
        times, amplitudes = self._values["times"], self._values["amplitudes"]
        return [{"kind": "step", "amplitude_nA": float(a), "start_ms": float(t),
                 "stop_ms": float(times[k + 1]) if k + 1 < times.size else 1e300}
                for k, (t, a) in enumerate(zip(times, amplitudes))]


class ACSource(AsPyNN, _CurrentSource, electrodes.ACSource):

    def pieces(self):
        return [{"kind": "sine", "amplitude_nA": float(self._value("amplitude")), "offset_nA": float(self._value("offset")),
                 "frequency_hz": float(self._value("frequency")), "phase_deg": float(self._value("phase")),
                 "start_ms": self._round(self._value("start")), "stop_ms": self._round(self._value("stop"))}]


class NoisyCurrentSource(AsPyNN, _CurrentSource, electrodes.NoisyCurrentSource):

    def pieces(self):
        return [{"kind": "noise", "mean_nA": float(self._value("mean")), "stdev_nA": float(self._value("stdev")),
                 "interval_ms": max(float(self._value("dt")), state.dt),
                 "start_ms": self._round(self._value("start")), "stop_ms": self._round(self._value("stop"))}]
