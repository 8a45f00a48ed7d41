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

    def __init__(self, state, brain, names, projection_index, trace_interval_ms):
        self.state, self.brain, self.names = state, brain, names
        self.projection_index = projection_index
        self.trace_interval_ms = trace_interval_ms
        self.population_ranges = []
        self.events = {}  # brain step → [(engine population, state column, values)]

    def bind(self, trial):
        self.trial = trial
        ranges = {name: (first, size) for name, first, size, _ in trial._core.populations}
        self.population_ranges = [ranges[n] for n in self.names]
        self.engine_index = {name: k for k, (name, *_rest) in enumerate(trial._core.populations)}

    def schedule_rates(self, k, population):
        """A Poisson source's rate, on from `start` for `duration` per cell: the rate column changes at
        those times, between steps."""
        P = population._parameters
        rate, start, duration = (np.asarray(P[n], dtype=float) for n in ("rate", "start", "duration"))
        stop = start + duration
        times = {0.0} | {t for t in np.concatenate([start, stop]) if t < LONGEST_S * 1e3}
        engine_k = self.engine_index[self.names[k]]
        for t in sorted(times):
            step = int(round(t / self.state.dt))
            on = (start <= t + 1e-9) & (t + 1e-9 < stop)
            self.events.setdefault(step, []).append((engine_k, "rate_hz", np.where(on, rate, 0.0).tolist()))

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

    def signals(self, k, variable, indices, interval_ms, t_from_ms):
        population = self.state.populations[k]
        engine_var, scale = population.celltype.state[variable]
        names, t_ms, column, value = self.trial._core.traces()
        where = {n: c for c, n in enumerate(names)}
        t_ms = np.asarray(t_ms)
        columns = np.asarray(column)
        values = np.asarray(value)
        every = max(1, int(round(interval_ms / self.trace_interval_ms)))
        out = []
        for i in indices:
            c = where[f"brain.{self.names[k]}[{i}].{engine_var}"]
            mask = columns == c
            times, series = t_ms[mask], values[mask] * scale
            keep = times >= t_from_ms - 1e-9
            out.append(series[keep][::every])
        n = min(len(s) for s in out)
        return np.column_stack([s[:n] for s in out])


def compile_network(state):
    brain = {"dt_ms": state.dt, "populations": [], "projections": [], "stimuli": [],
             "record": {"spikes": "all", "connections": True, "traces": []}}
    names, taken = [], set()
    for k, p in enumerate(state.populations):
        names.append(engine_name(p.label, k, taken))
    for k, p in enumerate(state.populations):
        brain["populations"].append(_population(p, names[k], brain["stimuli"]))
    for source in state.current_sources:
        _current_source(source, state, names, brain["stimuli"])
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
    return Compiled(state, brain, names, projection_index, interval), brain


def _population(p, name, stimuli):
    celltype = p.celltype
    values = {n: _uniform(p, n) for n in celltype.default_parameters
              if n not in ("i_offset", "spike_times", "rate", "start", "duration")}
    if "rate" in celltype.default_parameters:
        values["rate"] = 0.0  # per cell, in the state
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


def _current_source(source, state, names, stimuli):
    by_population = {}
    for cell in source._targets:
        k = state.populations.index(cell.parent)
        by_population.setdefault(k, []).append(cell.parent.id_to_index(int(cell)))
    for k, indices in by_population.items():
        for start, stop, amplitude in source.steps():
            if amplitude == 0 or stop <= start:
                continue
            for first, count in _runs(indices):
                entry = {"name": f"{names[k]}.{type(source).__name__}.{len(stimuli)}", "target": names[k], "kind": "step",
                         "first": first, "count": count, "amplitude_nA": amplitude, "start_ms": start}
                if stop < 1e11:
                    entry["stop_ms"] = stop
                stimuli.append(entry)


def _weight_key(post_population):
    return "weight_nS" if post_population.celltype.conductance_based else "weight_pA"


def _scaled(value, factor):
    if isinstance(value, dict):
        (kind, (a, b)), = value.items()
        return {kind: [a * factor, b * factor]}
    return value * factor


def _synapse_blocks(prj, key):
    p = dict(prj.synapse_parameters)
    blocks = prj.synapse_type.engine(p) if hasattr(prj.synapse_type, "engine") else {}
    stdp = blocks.get("stdp")
    if stdp:
        unit = key.split("_")[1]
        stdp[f"w_min_{unit}"] = stdp.pop("w_min") * 1e3
        stdp[f"w_max_{unit}"] = stdp.pop("w_max") * 1e3
    return blocks


def _projection(prj, state, names, index):
    if prj.rule is not None:
        pre_k, post_k = state.populations.index(prj.pre), state.populations.index(prj.post)
        key = _weight_key(prj.post)
        rule = dict(prj.rule)
        weight, delay = rule.pop("weight"), rule.pop("delay")
        return [dict(rule, name=f"projection{index}", **{"from": names[pre_k], "to": names[post_k]},
                     receptor=prj.receptor_type, **{key: _scaled(weight, 1e3)}, delay_ms=delay, **_synapse_blocks(prj, key))]
    pre_ids, post_ids, weights, delays = prj._pending
    firsts = np.array([int(p.first_id) for p in state.populations])
    pre_pop = np.searchsorted(firsts, pre_ids, side="right") - 1
    post_pop = np.searchsorted(firsts, post_ids, side="right") - 1
    groups = sorted(set(zip(pre_pop.tolist(), post_pop.tolist())))
    if not groups:  # no connection made: an empty projection between the first populations involved
        groups = [(_first_population(prj.pre, state), _first_population(prj.post, state))]
    entries = []
    for a, b in groups:
        mask = (pre_pop == a) & (post_pop == b)
        key = _weight_key(state.populations[b])
        pairs = np.column_stack([pre_ids[mask] - firsts[a], post_ids[mask] - firsts[b], weights[mask] * 1e3, delays[mask]])
        entries.append(dict(name=f"projection{index + len(entries)}", **{"from": names[a], "to": names[b]},
                            receptor=prj.receptor_type, rule="explicit",
                            pairs=[[int(i), int(j), w, d] for i, j, w, d in pairs.tolist()], **{key: 0.0},
                            delay_ms=state.dt, **_synapse_blocks(prj, key)))
    return entries


def _first_population(cells, state):
    while hasattr(cells, "parent") or hasattr(cells, "populations"):
        cells = cells.populations[0] if hasattr(cells, "populations") else cells.parent
    return state.populations.index(cells)


def build_trial(state):
    compiled, brain = compile_network(state)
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
    if "rate" in p.celltype.default_parameters:
        compiled.schedule_rates(k, p)
