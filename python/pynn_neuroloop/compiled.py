"""A compiled network bound to its trial: the schedule of changes between steps (sources switching
on and off), the initial state, and the readers of the trial's records in PyNN's terms."""

import numpy as np

from .layout import rate_parameter

LONGEST_S = 1e6  # the trial's duration: runs may go on to here


class Compiled:
    def __init__(self, state, layout, brain, projection_index, trace_interval_ms, first_step, source_stimuli):
        self.state, self.layout, self.brain = state, layout, brain
        self.first_step = first_step  # the brain step this trial's first loop step simulates
        self.projection_index = projection_index
        self.trace_interval_ms = trace_interval_ms
        self.source_stimuli = source_stimuli  # id(current source) → names of its stimuli on its first cell
        # the spike times each source was given when this trial was built
        self.given_times = {k: np.array(p._parameters["spike_times"], copy=True) for k, p in enumerate(state.populations)
                            if type(p.celltype).__name__ == "SpikeSourceArray"}
        self.events = {}  # brain step → [(engine population, state column, values)]
        self.rates = []   # per Poisson part: (engine population, rate, start, stop)

    def bind(self, trial):
        self.trial = trial
        self.ranges = {name: (first, size) for name, first, size, _ in trial._core.populations}
        self.engine_index = {name: k for k, (name, *_rest) in enumerate(trial._core.populations)}
        for k, p in enumerate(self.state.populations):
            self.write_initial_values(k, p)
            if rate_parameter(p.celltype) in p.celltype.default_parameters:
                self._schedule_rates(k, p)

    def _parts(self, k):
        for name, _values, cells in self.layout.parts[k]:
            yield self.engine_index[name], cells

    def write_initial_values(self, k, p):
        for engine_k, cells in self._parts(k):
            for variable, values in p._initial.items():
                target = p.celltype.state.get(variable)
                if target is None or target[0].startswith("g_"):
                    continue
                column = np.asarray(values, dtype=float)[cells] / target[1]
                self.trial._core.set_state_column(engine_k, target[0], column.tolist())

    def _schedule_rates(self, k, population):
        """A source's rate, on from `start` for `duration`, per cell: its rate column changes at those
        times, between steps."""
        P = population._parameters
        rate, start, duration = (np.asarray(P[n], dtype=float) for n in (rate_parameter(population.celltype), "start", "duration"))
        stop = start + duration
        times = sorted({t for t in np.concatenate([start, stop]) if t < LONGEST_S * 1e3} | {0.0})
        for engine_k, cells in self._parts(k):
            part = (engine_k, rate[cells], start[cells], stop[cells])
            self.rates.append(part)
            for t in times:
                step = int(round(t / self.state.dt))
                self.events.setdefault(step, []).append((engine_k, "rate_hz", self._rates_at(*part[1:], step)))

    def _rates_at(self, rate, start, stop, step):
        t = step * self.state.dt
        return np.where((start <= t + 1e-9) & (t + 1e-9 < stop), rate, 0.0).tolist()

    def resume(self, step):
        """After the state of an earlier trial was adopted at `step`: the sources' rates as they are
        now, and spike times counted from the first (the generator skips those already past)."""
        for engine_k, rate, start, stop in self.rates:
            self.trial._core.set_state_column(engine_k, "rate_hz", self._rates_at(rate, start, stop, step))
        for k, p in enumerate(self.state.populations):
            if type(p.celltype).__name__ == "SpikeSourceArray":
                for engine_k, cells in self._parts(k):
                    self.trial._core.set_state_column(engine_k, "next_spike", [0.0] * cells.size)

    def apply_events(self, step):
        for engine_k, column, values in self.events.get(step, []):
            self.trial._core.set_state_column(engine_k, column, values)

    def next_event(self, step):
        later = [s for s in self.events if s > step]
        return min(later) if later else None

    def spikes(self, k):
        """(cell index in PyNN population k, time [ms]) of every spike of this trial."""
        steps, neurons = self.trial._core.spikes()
        cells, times = [], []
        for name, _values, part_cells in self.layout.parts[k]:
            first, size = self.ranges[name]
            mask = (neurons >= first) & (neurons < first + size)
            cells.append(part_cells[neurons[mask].astype(int) - first])
            times.append(np.asarray(steps[mask], dtype=float) * self.state.dt)
        cells, times = np.concatenate(cells), np.concatenate(times)
        times = times + getattr(self.state.populations[k].celltype, "spike_delay_steps", 0) * self.state.dt
        if type(self.state.populations[k].celltype).__name__ == "SpikeSourceArray":
            times = self._given_times(k, cells, times)
        return cells, times

    def _given_times(self, k, cells, times):
        """A spike source's spikes at the times it was given, not at the start of their step: the
        engine delivers them in that step, as NEURON's event queue delivers at the given time."""
        given = self.given_times[k]
        out = times.copy()
        for cell in np.unique(cells):
            listed = np.sort(np.asarray(getattr(given[cell], "value", given[cell]), dtype=float))
            step_of = np.floor(listed / self.state.dt + 1e-9)
            mine = np.flatnonzero(cells == cell)
            at = np.searchsorted(step_of, np.rint(times[mine] / self.state.dt))
            ok = at < listed.size
            out[mine[ok]] = listed[at[ok]]
        return out

    def connections(self, projection):
        """A projection the engine drew, read back: [pre, post, weight, delay] in PyNN units."""
        (engine_k, _rows, _ids), = self.projection_index[id(projection)]
        pre, post, weight, delay = self.trial._core.connections(engine_k)
        delay_ms = delay.astype(float) * self.state.dt - self.extra_delays[id(projection)]
        return [pre.astype(int), post.astype(int), weight / self.weight_scales[id(projection)], delay_ms]

    def weights(self, projection, table_ids):
        """The weights now of a projection given as a list, in the order of its table, whose
        connections' IDs are `table_ids` (plasticity changes them as the trial runs)."""
        out = np.zeros(table_ids[0].size)
        for engine_k, rows, (pre_cells, post_cells) in self.projection_index[id(projection)]:
            pre, post, weight, _delay = self.trial._core.connections(engine_k)
            engine_order = np.lexsort((post_cells[post.astype(int)], pre_cells[pre.astype(int)]))
            table_order = np.lexsort((table_ids[1][rows], table_ids[0][rows]))
            out[rows[table_order]] = weight[engine_order] / self.weight_scales[id(projection)]
        return out

    def trace_name(self, k, cell, engine_var):
        g = self.layout.part_of[k][cell]
        return f"brain.{self.layout.parts[k][g][0]}[{self.layout.local_of[k][cell]}].{engine_var}"

    def traces(self, wanted, t_from_ms):
        """{trace name: (t [ms], values)} of this trial from t_from_ms on, for the names wanted."""
        names, t_ms, column, value = self.trial._core.traces()
        t_ms = np.asarray(t_ms) + self.first_step * self.state.dt
        column, value = np.asarray(column), np.asarray(value)
        out = {}
        for c, n in enumerate(names):
            if n in wanted:
                mask = (column == c) & (t_ms >= t_from_ms - 1e-9)
                out[n] = (t_ms[mask], value[mask])
        return out


def signals(state, k, variable, indices, interval_ms, t_from_ms):
    """The samples of `variable` of cells `indices` of population k, [sample, cell], at the
    population's interval, over every trial of the segment (each later one from its second sample:
    its first is the previous one's last)."""
    engine_var, scale = state.populations[k].celltype.state[variable]
    columns = [[] for _ in indices]
    for n, (_trial, compiled) in enumerate(state.trials()):
        names = {compiled.trace_name(k, i, engine_var): m for m, i in enumerate(indices)}
        for name, (_t, v) in compiled.traces(names, t_from_ms).items():
            columns[names[name]].append(v[1:] if n > 0 and columns[names[name]] else v)
    every = max(1, int(round(interval_ms / state.compiled.trace_interval_ms)))
    series = [np.concatenate(c)[::every] * scale if c else np.zeros(0) for c in columns]
    length = min(len(x) for x in series)
    return np.column_stack([x[:length] for x in series])
