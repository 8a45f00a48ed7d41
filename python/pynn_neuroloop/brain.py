"""The network PyNN describes, compiled into an engine brain (the brain-file schema of
brains/README.md, as a dict) and a trial that runs it.

Units go from PyNN's (nF, µS, nA, mV, ms) to the engine's (pF, nS, pA, mV, ms). A population's
parameters must be the same for all its cells, except i_offset and, for spike sources, their
rates and spike times; state variables may differ per cell and are written into the engine's
state after the build.
"""

import math
import re

import numpy as np
from pyNN import errors
import neuroloop

LONGEST_S = 1e6  # the trial's duration: runs may go on to here


def engine_name(label, k, taken):
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", label or "") or f"population{k}"
    if name[0] == "." or name in taken:
        name = f"p{k}_{name.lstrip('.')}"
    taken.add(name)
    return name


def _uniform(population, name):
    values = np.asarray(population._parameters[name])
    first = values.flat[0]
    if values.dtype != object and not np.all(values == first):
        raise errors.InvalidParameterValueError(
            f"pyNN.neuroloop needs '{name}' to be the same for every cell of {population.label!r} "
            "(an engine population shares its model's parameters); make one population per value")
    return float(first) if values.dtype != object else first


def _runs(indices):
    """Consecutive runs of sorted indices, as (first, count)."""
    indices = np.unique(np.asarray(indices, dtype=int))
    if indices.size == 0:
        return []
    breaks = np.flatnonzero(np.diff(indices) != 1) + 1
    return [(int(run[0]), int(run.size)) for run in np.split(indices, breaks)]


class Compiled:
    """What the build made: the engine names of populations and projections, and the readers of
    the trial's records in PyNN's terms."""

    def __init__(self, state, brain, names, projection_index, trace_interval_ms, first_step):
        self.state, self.brain, self.names = state, brain, names
        self.first_step = first_step  # the brain step this trial's first loop step simulates
        self.projection_index = projection_index
        self.trace_interval_ms = trace_interval_ms
        self.population_ranges = []
        self.events = {}  # brain step → [(engine population, state column, values)]
        self.rates = []   # per Poisson source: (engine population, rate, start, stop)

    def bind(self, trial):
        self.trial = trial
        ranges = {name: (first, size) for name, first, size, _ in trial._core.populations}
        self.population_ranges = [ranges[n] for n in self.names]
        self.engine_index = {name: k for k, (name, *_rest) in enumerate(trial._core.populations)}

    def schedule_rates(self, k, population):
        """A Poisson source's rate, on from `start` for `duration` per cell: the rate column changes at
        those times, between steps."""
        P = population._parameters
        rate_name = getattr(population.celltype, "rate_parameter", "rate")
        rate, start, duration = (np.asarray(P[n], dtype=float) for n in (rate_name, "start", "duration"))
        stop = start + duration
        times = {t for t in np.concatenate([start, stop]) if t < LONGEST_S * 1e3}
        engine_k = self.engine_index[self.names[k]]
        self.rates.append((engine_k, rate, start, stop))
        for t in sorted(times):
            step = int(round(t / self.state.dt))
            self.events.setdefault(step, []).append((engine_k, "rate_hz", self._rates_at(rate, start, stop, step)))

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
                self.trial._core.set_state_column(self.engine_index[self.names[k]], "next_spike", [0.0] * p.size)

    def apply_events(self, step):
        for engine_k, column, values in self.events.get(step, []):
            self.trial._core.set_state_column(engine_k, column, values)

    def next_event(self, step):
        later = [s for s in self.events if s > step]
        return min(later) if later else None

    def spike_time_ms(self, steps):
        return np.asarray(steps, dtype=float) * self.state.dt

    def connections(self, projection):
        index = self.projection_index[id(projection)]
        pre, post, weight, delay = self.trial._core.connections(index)
        scale = 1e-3  # nS → µS, pA → nA
        return [pre.astype(int), post.astype(int), weight * scale, delay.astype(float) * self.state.dt]

    def traces(self, name_of, t_from_ms):
        """{trace name: (t [ms], values)} of this trial from t_from_ms on."""
        names, t_ms, column, value = self.trial._core.traces()
        t_ms = np.asarray(t_ms) + self.first_step * self.state.dt
        column, value = np.asarray(column), np.asarray(value)
        out = {}
        for c, n in enumerate(names):
            if n in name_of:
                mask = (column == c) & (t_ms >= t_from_ms - 1e-9)
                out[n] = (t_ms[mask], value[mask])
        return out


def signals(state, k, variable, indices, interval_ms, t_from_ms):
    """The samples of `variable` of cells `indices` of population k, [sample, cell], at the
    population's interval, over every trial of the segment (each later one from its second sample:
    its first is the previous one's last)."""
    population = state.populations[k]
    engine_var, scale = population.celltype.state[variable]
    columns = [[] for _ in indices]
    for n, (_trial, compiled) in enumerate(state.trials()):
        names = {f"brain.{compiled.names[k]}[{i}].{engine_var}": m for m, i in enumerate(indices)}
        for name, (t, v) in compiled.traces(names, t_from_ms).items():
            columns[names[name]].append(v[1:] if n > 0 and len(columns[names[name]]) else v)
    every = max(1, int(round(interval_ms / state.compiled.trace_interval_ms)))
    series = [np.concatenate(c)[::every] * scale if c else np.zeros(0) for c in columns]
    length = min(len(x) for x in series)
    return np.column_stack([x[:length] for x in series])


def compile_network(state, first_step=0):
    brain = {"dt_ms": state.dt, "populations": [], "projections": [], "stimuli": [],
             "record": {"spikes": "all", "connections": True, "traces": []}}
    names, taken = [], set()
    for k, p in enumerate(state.populations):
        names.append(engine_name(p.label, k, taken))
    for k, p in enumerate(state.populations):
        brain["populations"].append(_population(p, names[k], brain["stimuli"]))
    source_stimuli = {}
    for source in state.current_sources:
        _current_source(source, state, names, brain["stimuli"], source_stimuli)
    projection_index = {}
    for prj in state.projections:
        for entry in _projection(prj, state, names, len(brain["projections"])):
            projection_index.setdefault(id(prj), len(brain["projections"]))
            brain["projections"].append(entry)
    intervals = [r.sampling_interval for p in state.populations for r in [p.recorder]
                 if any(v != "spikes" and ids for v, ids in r.recorded.items())]
    interval = min(intervals) if intervals else state.dt
    if intervals:
        brain["record"]["trace_interval_ms"] = interval
    for k, p in enumerate(state.populations):
        for variable, ids in p.recorder.recorded.items():
            if variable == "spikes" or not ids:
                continue
            if variable not in p.celltype.state:
                raise errors.RecordingError(variable, p.celltype)
            indices = sorted(p.id_to_index(np.array([int(i) for i in ids])).tolist())
            engine_var = p.celltype.state[variable][0]
            brain["record"]["traces"].append({"population": names[k], "neurons": indices, "variable": engine_var})
    if not brain["stimuli"]:
        del brain["stimuli"]
    if not brain["projections"]:
        del brain["projections"]
    compiled = Compiled(state, brain, names, projection_index, interval, first_step)
    compiled.source_stimuli = source_stimuli
    return compiled, brain


def _population(p, name, stimuli):
    celltype = p.celltype
    rate = getattr(celltype, "rate_parameter", "rate")
    values = {n: _uniform(p, n) for n in celltype.default_parameters
              if n not in ("i_offset", "spike_times", rate, "start", "duration")}
    entry = dict(celltype.engine(values), name=name, size=p.size)
    if celltype.__class__.__name__ == "SpikeSourceArray":
        times = np.asarray(p._parameters["spike_times"])
        entry["spike_times_ms"] = [[float(t) for t in np.asarray(getattr(s, "value", s), dtype=float)] for s in times]
    if "i_offset" in celltype.default_parameters:
        offsets = np.asarray(p._parameters["i_offset"], dtype=float)
        for amplitude in np.unique(offsets[offsets != 0]):
            for first, count in _runs(np.flatnonzero(offsets == amplitude)):
                stimuli.append({"name": f"{name}.i_offset.{len(stimuli)}", "target": name, "kind": "step",
                                "first": first, "count": count, "amplitude_nA": float(amplitude)})
    return entry


def _current_source(source, state, names, stimuli, recorded):
    """A current source's pieces on each run of consecutive target cells; the names of those on
    its first target cell, whose current source.get_data() reports."""
    by_population = {}
    for cell in source._targets:
        k = state.populations.index(cell.parent)
        by_population.setdefault(k, []).append(cell.parent.id_to_index(int(cell)))
    for n, (k, indices) in enumerate(by_population.items()):
        for piece in source.pieces():
            silent = piece["kind"] == "step" and piece["amplitude_nA"] == 0
            if silent or piece["stop_ms"] <= piece["start_ms"]:
                continue
            for m, (first, count) in enumerate(_runs(indices)):
                entry = dict(piece, name=f"{names[k]}.{type(source).__name__}.{len(stimuli)}", target=names[k],
                             first=first, count=count)
                if entry["stop_ms"] >= 1e11:
                    del entry["stop_ms"]
                if n == 0 and m == 0:
                    recorded.setdefault(id(source), []).append(entry["name"])
                stimuli.append(entry)


def _weight_key(post_population):
    return "weight_nS" if post_population.celltype.conductance_based else "weight_pA"


def _scaled(value, factor):
    if isinstance(value, dict):
        (kind, (a, b)), = value.items()
        return {kind: [a * factor, b * factor]}
    return value * factor


def _synapse_blocks(prj, key, params):
    blocks = prj.synapse_type.engine(params) if hasattr(prj.synapse_type, "engine") else {}
    stdp = blocks.get("stdp")
    if stdp:
        unit = key.split("_")[1]
        stdp[f"w_min_{unit}"] = stdp.pop("w_min") * 1e3
        stdp[f"w_max_{unit}"] = stdp.pop("w_max") * 1e3
    return blocks


def _projection(prj, state, names, index):
    """The engine projections of one PyNN projection: its rule, or its connections as lists, one
    per pair of populations and set of synapse parameters (the engine's are a projection's)."""
    if prj.rule is not None:
        pre_k, post_k = state.populations.index(prj.pre), state.populations.index(prj.post)
        key = _weight_key(prj.post)
        rule = dict(prj.rule)
        weight, delay = rule.pop("weight"), rule.pop("delay")
        return [dict(rule, name=f"projection{index}", **{"from": names[pre_k], "to": names[post_k]},
                     receptor=prj.receptor_type, **{key: _scaled(weight, 1e3)}, delay_ms=delay,
                     **_synapse_blocks(prj, key, prj._constants))]
    pre_ids, post_ids = prj._ids
    weights, delays = prj._connections[2], prj._connections[3]
    firsts = np.array([int(p.first_id) for p in state.populations])
    pre_pop = np.searchsorted(firsts, pre_ids, side="right") - 1
    post_pop = np.searchsorted(firsts, post_ids, side="right") - 1
    names_of_params = sorted(prj._params)
    params = np.column_stack([prj._params[n] for n in names_of_params]) if names_of_params else np.zeros((pre_ids.size, 0))
    keys = [(a, b) + tuple(row) for a, b, row in zip(pre_pop.tolist(), post_pop.tolist(), params.tolist())]
    groups = sorted(set(keys))
    if not groups:  # no connection made: an empty projection between the first populations involved
        first = {n: float(prj.synapse_type.native_parameters[n].base_value) for n in prj.synapse_type.native_parameters.keys()
                 if n not in ("weight", "delay") and np.isscalar(prj.synapse_type.native_parameters[n].base_value)}
        groups = [(_first_population(prj.pre, state), _first_population(prj.post, state)) + tuple(first.get(n, 0.0) for n in names_of_params)]
        names_of_params = sorted(first) if not names_of_params else names_of_params
    key_array = np.array(keys, dtype=float).reshape(len(keys), -1)
    entries = []
    for group in groups:
        a, b = int(group[0]), int(group[1])
        mask = np.all(key_array == np.array(group, dtype=float), axis=1) if keys else np.zeros(0, dtype=bool)
        key = _weight_key(state.populations[b])
        pairs = np.column_stack([pre_ids[mask] - firsts[a], post_ids[mask] - firsts[b], weights[mask] * 1e3, delays[mask]])
        entries.append(dict(name=f"projection{index + len(entries)}", **{"from": names[a], "to": names[b]},
                            receptor=prj.receptor_type, rule="explicit",
                            pairs=[[int(i), int(j), w, d] for i, j, w, d in pairs.tolist()], **{key: 0.0},
                            delay_ms=state.dt, **_synapse_blocks(prj, key, dict(zip(names_of_params, group[2:])))))
    return entries


def _first_population(cells, state):
    while hasattr(cells, "parent") or hasattr(cells, "populations"):
        cells = cells.populations[0] if hasattr(cells, "populations") else cells.parent
    return state.populations.index(cells)


def build_trial(state, first_step):
    compiled, brain = compile_network(state, first_step)
    scene = {"name": "pynn", "brain": brain, "duration_s": LONGEST_S, "seed": int(state.seed),
             "step_ms": state.dt, "video": False}
    trial = neuroloop.load(scene, threads=state.threads)
    compiled.bind(trial)
    for k, p in enumerate(state.populations):
        write_initial_values(compiled, trial, k, p)
    return trial, compiled


def write_initial_values(compiled, trial, k, p):
    engine_k = compiled.engine_index[compiled.names[k]]
    for variable, values in p._initial.items():
        target = p.celltype.state.get(variable)
        if target is None or target[0].startswith("g_"):
            continue
        trial._core.set_state_column(engine_k, target[0], (np.asarray(values, dtype=float) / target[1]).tolist())
    if getattr(p.celltype, "rate_parameter", "rate") in p.celltype.default_parameters:
        compiled.schedule_rates(k, p)
