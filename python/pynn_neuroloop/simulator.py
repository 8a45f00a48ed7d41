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
        self.min_delay = 0.1
        self.max_delay = 10.0
        self.threads = 1
        self.seed = 1
        self.trial = None
        self.clear()

    # the network
    def clear(self):
        self.recorders = set()
        self.populations = []
        self.projections = []
        self.current_sources = []
        self.id_counter = 0
        self.segment_counter = -1
        self.discard()
        self.reset()

    def discard(self):
        """Drops the compiled trial: the network changed in a way it cannot follow."""
        if self.trial is not None:
            self.trial.close()
        self.trial = None
        self.compiled = None

    def changed(self, what):
        """A change to the network after it was compiled: before the first step it recompiles, after
        it the engine cannot take it without starting again (reset())."""
        if self.trial is None:
            return
        if self.steps_done == 0:
            self.discard()
            return
        raise NotImplementedError(
            f"{what} after the simulation has started: pyNN.neuroloop compiles the network into the "
            "engine at the first run(); change it before run() or after reset()")

    @property
    def steps_done(self):
        return 0 if self.trial is None else self.trial._core.steps_done

    @property
    def t(self):
        return self.t_start + self.steps_done * self.dt

    def ensure_compiled(self):
        if self.trial is None:
            from . import brain
            self.trial, self.compiled = brain.build_trial(self)
        return self.trial

    def run(self, simtime):
        trial = self.ensure_compiled()
        target = self.steps_done + int(round(simtime / self.dt))
        # in pieces between the scheduled changes (sources switching on and off)
        while self.steps_done < target:
            self.compiled.apply_events(self.steps_done)
            upto = min(target, self.compiled.next_event(self.steps_done) or target)
            trial.step(upto - self.steps_done)
            self.check(trial)
        self.running = True

    def run_until(self, tstop):
        self.run(tstop - self.t)

    @staticmethod
    def check(trial):
        failure = trial.failure
        if failure:
            raise NotImplementedError(f"the simulation failed: {failure}") if "numerical" not in failure \
                else ArithmeticError(failure)

    def initial_values_changed(self, population):
        """initialize() sets the state now, and what reset() returns to."""
        if self.trial is not None:
            from . import brain
            brain.write_initial_values(self.compiled, self.trial, self.populations.index(population), population)

    def reset(self):
        self.discard()
        self.running = False
        self.t_start = 0
        self.segment_counter += 1


state = State()


def spike_times_of(population_index, trial, dt):
    """(neuron index within the population, time [ms]) of every spike so far."""
    steps, neurons = trial._core.spikes()
    first, size = state.compiled.population_ranges[population_index]
    mask = (neurons >= first) & (neurons < first + size)
    return neurons[mask] - first, state.compiled.spike_time_ms(steps[mask])


def as_array(values, size):
    a = np.asarray(values, dtype=float)
    return np.full(size, float(a)) if a.ndim == 0 else a
