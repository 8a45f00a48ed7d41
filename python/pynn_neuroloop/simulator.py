"""The state of a pyNN.neuroloop simulation: the network as PyNN describes it, and the engine's
trial that runs it.

PyNN builds a network call by call; the engine builds a brain once, whole. So the network is
kept here as PyNN gives it, and compiled into an engine brain (`brain.compile`) when it is first
needed: at the first run(), or when a projection's connections are asked for. The compiled
trial then runs in process through the `neuroloop` module. reset() discards the trial; the next
run() compiles the network again, with the parameters it then has, from time 0.
"""

import numpy as np
from pyNN import common

name = "NeuroLoop"


class ID(int, common.IDMixin):
    def __init__(self, n):
        int.__init__(n)
        common.IDMixin.__init__(self)


class State(common.control.BaseState):
    def __init__(self):
        common.control.BaseState.__init__(self)
        self.mpi_rank = 0
        self.num_processes = 1
        self.dt = 0.1
        self._min_delay = 0.1
        self.max_delay = 10.0
        self.threads = 1
        self.seed = 1
        self.engine_connectors = True
        self.trial, self.compiled, self.past, self.dirty = None, None, [], False
        self.clear()

    @property
    def min_delay(self):
        """As set up, or with "auto" the shortest delay of any projection (the time step without one)."""
        if self._min_delay != "auto":
            return self._min_delay
        delays = [prj.rule["delay"] if prj.rule is not None and not isinstance(prj.rule["delay"], dict)
                  else float(np.min(prj._table()[3])) for prj in self.projections if prj.rule is not None or len(prj)]
        return min(delays) if delays else self.dt

    @min_delay.setter
    def min_delay(self, value):
        self._min_delay = value

    # the network
    def clear(self):
        self.recorders = set()
        self.populations = []
        self.projections = []
        self.current_sources = []
        self.write_on_end = []
        self.id_counter = 0
        self.segment_counter = -1
        self.reset()

    def discard(self):
        """Drops the compiled trials: the next run() compiles the network from time 0."""
        for trial, _compiled in self.past:
            trial.close()
        if self.trial is not None:
            self.trial.close()
        self.trial, self.compiled, self.past, self.dirty = None, None, [], False

    def changed(self, what):
        """The network changed. Before the first step the next run compiles it afresh; after it,
        the next run builds it again with the change and carries the simulation's state over."""
        if self.trial is None:
            return
        if self.step == 0:
            self.discard()
        else:
            self.dirty = True

    @property
    def step(self):
        """Brain steps simulated in this segment."""
        return 0 if self.trial is None else self.compiled.first_step + self.trial._core.steps_done

    @property
    def t(self):
        return self.step * self.dt

    def ensure_compiled(self):
        if self.trial is None:
            from . import brain
            self.trial, self.compiled = brain.build_trial(self, first_step=0)
        elif self.dirty:
            self.rebuild()
        return self.trial

    def rebuild(self):
        """The changed network as a new trial that goes on from the old one's state: every
        projection as the connections it has now (their weights as plasticity left them)."""
        from . import brain
        for prj in self.projections:
            prj._materialize()
        trial, compiled = brain.build_trial(self, first_step=self.step)
        trial._core.adopt_dynamics(self.trial._core)
        compiled.resume(self.step)
        self.past.append((self.trial, self.compiled))
        self.trial, self.compiled, self.dirty = trial, compiled, False

    def trials(self):
        """(trial, compiled) of this segment, oldest first."""
        return self.past + ([(self.trial, self.compiled)] if self.trial is not None else [])

    def run(self, simtime):
        trial = self.ensure_compiled()
        target = self.step + int(round(simtime / self.dt))
        # in pieces between the scheduled changes (sources switching on and off)
        while self.step < target:
            self.compiled.apply_events(self.step)
            upto = min(target, self.compiled.next_event(self.step) or target)
            trial.step(upto - self.step)
            self.check(trial)
        self.running = True

    def run_until(self, tstop):
        self.run(tstop - self.t)

    @staticmethod
    def check(trial):
        failure = trial.failure
        if failure:
            raise ArithmeticError(f"the simulation failed: {failure}")

    def initial_values_changed(self, population):
        """initialize() sets the state now, and what reset() returns to."""
        if self.trial is not None:
            self.compiled.write_initial_values(self.populations.index(population), population)

    def reset(self):
        self.discard()
        self.running = False
        self.t_start = 0
        self.segment_counter += 1


state = State()


def spike_times_of(population_index):
    """(cell index within the population, time [ms]) of every spike of this segment."""
    found = [compiled.spikes(population_index) for _trial, compiled in state.trials()]
    if not found:
        return np.zeros(0, dtype=int), np.zeros(0)
    return np.concatenate([c for c, _t in found]), np.concatenate([t for _c, t in found])


def as_array(values, size):
    a = np.asarray(values, dtype=float)
    return np.full(size, float(a)) if a.ndim == 0 else a
