"""Populations, views and assemblies: PyNN's, with parameters and initial values kept here as
arrays until the network is compiled into the engine."""

import numpy as np
from pyNN import common, errors
from pyNN.standardmodels import StandardCellType
from pyNN.parameters import ParameterSpace, simplify
from . import simulator
from .recording import Recorder


class Assembly(common.Assembly):
    _simulator = simulator


class PopulationView(common.PopulationView):
    _assembly_class = Assembly
    _simulator = simulator

    def _get_parameters(self, *names):
        return ParameterSpace({name: simplify(self.parent._parameters[name][self.mask]) for name in names},
                              shape=(self.size,))

    def _set_parameters(self, parameter_space):
        simulator.state.changed("changing cell parameters")
        parameter_space.evaluate(simplify=False)
        for name, value in parameter_space.items():
            self.parent._parameters[name][self.mask] = value
        _check_spike_times(self.parent._parameters)

    def _set_initial_value_array(self, variable, initial_values):
        self.parent._initial[variable][self.mask] = _evaluated(initial_values, self.size)
        simulator.state.initial_values_changed(self.parent)

    def _get_view(self, selector, label=None):
        return PopulationView(self, selector, label)


def _check_spike_times(parameters):
    for times in np.asarray(parameters.get("spike_times", [])).reshape(-1):
        values = np.asarray(getattr(times, "value", times), dtype=float)
        if np.any(np.diff(values) < 0):
            raise errors.InvalidParameterValueError("spike times must be in increasing order")


def _evaluated(value, size):
    if hasattr(value, "evaluate"):
        value.shape = (size,)
        return value.evaluate(simplify=False)
    return simulator.as_array(value, size)


class Population(common.Population):
    __doc__ = common.Population.__doc__
    _simulator = simulator
    _recorder_class = Recorder
    _assembly_class = Assembly

    def _create_cells(self):
        simulator.state.changed("creating a population")
        first = simulator.state.id_counter
        self.all_cells = np.array([simulator.ID(i) for i in range(first, first + self.size)], dtype=simulator.ID)
        self._mask_local = np.ones((self.size,), bool)
        parameter_space = self.celltype.native_parameters if isinstance(self.celltype, StandardCellType) \
            else self.celltype.parameter_space
        parameter_space.shape = (self.size,)
        parameter_space.evaluate(simplify=False)
        self._parameters = parameter_space.as_dict()
        _check_spike_times(self._parameters)
        self._initial = {name: np.zeros(self.size) for name in self.celltype.default_initial_values}
        for cell in self.all_cells:
            cell.parent = self
        simulator.state.id_counter += self.size
        simulator.state.populations.append(self)

    def _set_initial_value_array(self, variable, initial_values):
        self._initial[variable][:] = _evaluated(initial_values, self.size)
        simulator.state.initial_values_changed(self)

    def _get_view(self, selector, label=None):
        return PopulationView(self, selector, label)

    def _get_parameters(self, *names):
        return ParameterSpace({name: simplify(self._parameters[name]) for name in names}, shape=(self.size,))

    def _set_parameters(self, parameter_space):
        simulator.state.changed("changing cell parameters")
        parameter_space.evaluate(simplify=False)
        for name, value in parameter_space.items():
            self._parameters[name] = value
        _check_spike_times(self._parameters)
