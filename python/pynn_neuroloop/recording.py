"""Recording: spikes from the engine's spike log, state variables from its traces. The engine
samples every recorded variable at one interval (the finest any population asks for); each
population's signals are taken from it at that population's own interval."""

import numpy as np
from pyNN import recording
from . import simulator


class Recorder(recording.Recorder):
    _simulator = simulator

    def _record(self, variable, new_ids, sampling_interval=None):
        if sampling_interval is not None:
            self.sampling_interval = sampling_interval
        if new_ids and variable != "spikes":
            simulator.state.changed("recording a new variable")

    def _population_index(self):
        return simulator.state.populations.index(self.population)

    def _get_spiketimes(self, ids, clear=False):
        neurons, times = simulator.spike_times_of(self._population_index())
        first = int(self.population.first_id)
        wanted = np.isin(neurons + first, np.asarray([int(i) for i in ids], dtype=int))
        times = times[wanted]
        keep = times >= float(self._recording_start_time)
        return neurons[wanted][keep] + first, times[keep]

    def _get_all_signals(self, variable, ids, clear=False):
        state = simulator.state
        indices = [self.population.id_to_index(int(i)) for i in ids]
        if state.trial is None or not indices:
            return np.zeros((0, len(indices))), None
        from .compiled import signals
        return signals(state, self._population_index(), variable, indices, self.sampling_interval,
                       float(self._recording_start_time)), None

    def _local_count(self, variable, filter_ids=None):
        ids = self.filter_recorded(variable, filter_ids)
        counts = {int(i): 0 for i in ids}
        if ids:
            found, _ = self._get_spiketimes(ids)
            for i, n in zip(*np.unique(found, return_counts=True)):
                counts[int(i)] = int(n)
        return counts

    def _clear_simulator(self):
        pass

    def _reset(self):
        pass
