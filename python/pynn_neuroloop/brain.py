"""The network PyNN describes, compiled into an engine brain (the brain-file schema of
brains/README.md, as a dict) and a trial that runs it.

Units go from PyNN's (nF, µS, nA, mV, ms) to the engine's (pF, nS, pA, mV, ms). Each PyNN
population is one engine population, or several where its cells differ in a model parameter
(layout.py); state variables, i_offset, spike times and source rates may differ per cell.
"""

import numpy as np

from .compiled import Compiled, LONGEST_S
from .layout import Layout, rate_parameter


def _runs(indices):
    """Consecutive runs of indices, as (first, count)."""
    indices = np.unique(np.asarray(indices, dtype=int))
    if indices.size == 0:
        return []
    breaks = np.flatnonzero(np.diff(indices) != 1) + 1
    return [(int(run[0]), int(run.size)) for run in np.split(indices, breaks)]


def compile_network(state, first_step=0, inline_pairs=False):
    """The brain dict and its Compiled readers. Explicit projections' pairs go into the dict when
    `inline_pairs` (a brain exported as text), else into compiled.pairs as arrays for the build."""
    layout = Layout(state.populations)
    pairs = {}
    brain = {"dt_ms": state.dt, "populations": [], "projections": [], "stimuli": [],
             "record": {"spikes": "all", "connections": True, "traces": []}}
    for k, p in enumerate(state.populations):
        brain["populations"].extend(_population(p, layout.parts[k], brain["stimuli"]))
    source_stimuli = {}
    for source in state.current_sources:
        _current_source(source, state, layout, brain["stimuli"], source_stimuli)
    projection_index, weight_scales, extra_delays = {}, {}, {}
    for prj in state.projections:
        if prj.rule is not None and any(layout.split(state.populations.index(x)) for x in (prj.pre, prj.post)):
            prj._connect_here()  # the engine's rule draws between whole populations only
        entries = _projection(prj, state, layout, len(brain["projections"]), None if inline_pairs else pairs)
        projection_index[id(prj)] = [(len(brain["projections"]) + n, rows, ids) for n, (_e, rows, ids) in enumerate(entries)]
        weight_scales[id(prj)] = _weight_scale(state.populations[_first_population(prj.post, state)].celltype)
        extra_delays[id(prj)] = _extra_delay(prj.pre, state)
        brain["projections"].extend(e for e, _rows, _ids in entries)
    intervals = [p.recorder.sampling_interval for p in state.populations
                 if any(v != "spikes" and ids for v, ids in p.recorder.recorded.items())]
    interval = min(intervals) if intervals else state.dt
    if intervals:
        brain["record"]["trace_interval_ms"] = interval
    for k, p in enumerate(state.populations):
        for variable, ids in p.recorder.recorded.items():
            if variable == "spikes" or not ids:
                continue
            engine_var = p.celltype.state[variable][0]
            indices = p.id_to_index(np.array(sorted(int(i) for i in ids)))
            for g, local in layout.by_part(k, indices).items():
                brain["record"]["traces"].append({"population": layout.parts[k][g][0], "neurons": sorted(local.tolist()),
                                                  "variable": engine_var})
    for key in ("stimuli", "projections"):
        if not brain[key]:
            del brain[key]
    compiled = Compiled(state, layout, brain, projection_index, interval, first_step, source_stimuli)
    compiled.weight_scales, compiled.extra_delays, compiled.pairs = weight_scales, extra_delays, pairs
    return compiled, brain


def _population(p, parts, stimuli):
    entries = []
    offsets = np.asarray(p._parameters["i_offset"], dtype=float) if "i_offset" in p._parameters else None
    for name, values, cells in parts:
        entry = dict(p.celltype.engine(values), name=name, size=int(cells.size))
        if type(p.celltype).__name__ == "SpikeSourceArray":
            times = np.asarray(p._parameters["spike_times"])[cells]
            entry["spike_times_ms"] = [np.asarray(getattr(s, "value", s), dtype=float).tolist() for s in times]
        _uniform_state(p, cells, entry)
        if offsets is not None:
            mine = offsets[cells]
            for amplitude in np.unique(mine[mine != 0]):
                for first, count in _runs(np.flatnonzero(mine == amplitude)):
                    stimuli.append({"name": f"{name}.i_offset.{len(stimuli)}", "target": name, "kind": "step",
                                    "first": first, "count": count, "amplitude_nA": float(amplitude) * _current_scale(p.celltype)})
        entries.append(entry)
    return entries


def _uniform_state(p, cells, entry):
    """What the cells share of their initial state and rate, in the entry itself: a brain exported
    for a scene has no Python to write per-cell values after its build (a trial overwrites these)."""
    init = {}
    for variable, values in p._initial.items():
        target = p.celltype.state.get(variable)
        mine = np.asarray(values, dtype=float)[cells]
        if target is not None and not target[0].startswith("g_") and mine.size and np.all(mine == mine[0]):
            init[target[0]] = float(mine[0]) / target[1]
    if init:
        entry["init"] = init
    rate = rate_parameter(p.celltype)
    if rate in p._parameters and entry.get("model") == "poisson":
        P = p._parameters
        mine = np.asarray(P[rate], dtype=float)[cells]
        always = np.all(np.asarray(P["start"], dtype=float)[cells] <= 0) and np.all(np.asarray(P["duration"], dtype=float)[cells] >= 1e9)
        if mine.size and np.all(mine == mine[0]) and always:
            entry.setdefault("params", {})["rate_hz"] = float(mine[0])


def _current_source(source, state, layout, stimuli, recorded):
    """A current source's pieces on each run of consecutive target cells; the names of those on
    its first target cell, whose current source.get_data() reports."""
    by_population = {}
    for cell in source._targets:
        k = state.populations.index(cell.parent)
        by_population.setdefault(k, []).append(cell.parent.id_to_index(int(cell)))
    first_cell = True
    for k, indices in by_population.items():
        for g, local in layout.by_part(k, indices).items():
            name = layout.parts[k][g][0]
            for first, count in _runs(local):
                for piece in source.pieces():
                    if (piece["kind"] == "step" and piece["amplitude_nA"] == 0) or piece["stop_ms"] <= piece["start_ms"]:
                        continue
                    entry = dict(_scaled_current(piece, _current_scale(state.populations[k].celltype)),
                                 name=f"{name}.{type(source).__name__}.{len(stimuli)}", target=name, first=first, count=count)
                    if entry["stop_ms"] >= 1e11:
                        del entry["stop_ms"]
                    if first_cell:
                        recorded.setdefault(id(source), []).append(entry["name"])
                    stimuli.append(entry)
                first_cell = False


def _extra_delay(cells, state):
    """A spike of a cell reported at the end of its step reaches its targets a delay after that."""
    return getattr(state.populations[_first_population(cells, state)].celltype, "spike_delay_steps", 0) * state.dt


def _delayed(delay, extra):
    if isinstance(delay, dict):
        (kind, (a, b)), = delay.items()
        return {kind: [a + extra, b + extra] if kind == "uniform" else [a + extra, b]}
    return delay + extra


def _current_scale(celltype):
    """Injected nA as the engine's nA for `celltype` (Izhikevich's current is per pF)."""
    return getattr(celltype, "current_scale", 1.0)


def _scaled_current(piece, scale):
    return {k: v * scale if k in ("amplitude_nA", "offset_nA", "mean_nA", "stdev_nA") else v for k, v in piece.items()}


def _weight_scale(celltype):
    """PyNN's weight unit (µS, nA) to the engine's (nS, pA) for synapses onto `celltype`."""
    return getattr(celltype, "weight_scale", 1e3)


def _weight_key(celltype):
    return "weight_nS" if celltype.conductance_based else "weight_pA"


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
        scale = _weight_scale(prj.post.celltype)
        stdp[f"w_min_{unit}"] = stdp.pop("w_min") * scale
        stdp[f"w_max_{unit}"] = stdp.pop("w_max") * scale
    return blocks


def _projection(prj, state, layout, index, arrays):
    """The engine projections of one PyNN projection: its rule, or its connections as lists, one
    per pair of engine populations and set of synapse parameters (the engine's are a projection's);
    each with the projection's table rows it holds and its populations' cell IDs (None for a rule)."""
    if prj.rule is not None:
        pre_k, post_k = state.populations.index(prj.pre), state.populations.index(prj.post)
        key = _weight_key(prj.post.celltype)
        rule = dict(prj.rule)
        weight, delay = rule.pop("weight"), rule.pop("delay")
        return [(dict(rule, name=f"projection{index}", **{"from": layout.parts[pre_k][0][0], "to": layout.parts[post_k][0][0]},
                      receptor=prj.receptor_type, **{key: _scaled(weight, _weight_scale(prj.post.celltype))},
                      delay_ms=_delayed(delay, _extra_delay(prj.pre, state)),
                      **_synapse_blocks(prj, key, prj._constants)), None, None)]
    pre_ids, post_ids = prj._ids
    weights, delays = prj._connections[2], prj._connections[3] + _extra_delay(prj.pre, state)
    pre_k, pre_cell = _cells_of(state, pre_ids)
    post_k, post_cell = _cells_of(state, post_ids)
    pre_part, pre_local = _parts_of(layout, pre_k, pre_cell)
    post_part, post_local = _parts_of(layout, post_k, post_cell)
    param_names = sorted(prj._params)
    params = np.column_stack([prj._params[n] for n in param_names]) if param_names else np.zeros((pre_ids.size, 0))
    keys = np.column_stack([pre_k, pre_part, post_k, post_part, params]) if pre_ids.size else np.zeros((0, 4 + len(param_names)))
    groups = np.unique(keys, axis=0) if keys.size else []
    entries = []
    for group in groups:
        a, ga, b, gb = (int(x) for x in group[:4])
        mask = np.all(keys == group, axis=1)
        key = _weight_key(state.populations[b].celltype)
        name = f"projection{index + len(entries)}"
        columns = (pre_local[mask], post_local[mask], weights[mask] * _weight_scale(state.populations[b].celltype), delays[mask])
        if arrays is None:
            listed = [[int(i), int(j), w, d] for i, j, w, d in np.column_stack(columns).tolist()]
        else:
            arrays[name] = (columns[0].astype(np.uint32), columns[1].astype(np.uint32), columns[2].astype(float), columns[3].astype(float))
            listed = []
        entry = dict(name=name, **{"from": layout.parts[a][ga][0], "to": layout.parts[b][gb][0]},
                     receptor=prj.receptor_type, rule="explicit", pairs=listed, **{key: 0.0},
                     delay_ms=state.dt, **_synapse_blocks(prj, key, dict(zip(param_names, group[4:].tolist()))))
        # the table rows it holds, and the IDs of its engine populations' cells, to read weights back
        part_ids = (layout.parts[a][ga][2] + int(state.populations[a].first_id), layout.parts[b][gb][2] + int(state.populations[b].first_id))
        entries.append((entry, np.flatnonzero(mask), part_ids))
    return entries


def _first_population(cells, state):
    while hasattr(cells, "parent") or hasattr(cells, "populations"):
        cells = cells.populations[0] if hasattr(cells, "populations") else cells.parent
    return state.populations.index(cells)


def _parts_of(layout, ks, cells):
    """Each cell's part and index within it."""
    part, local = np.zeros(cells.size, dtype=int), np.zeros(cells.size, dtype=int)
    for k in np.unique(ks):
        mine = ks == k
        part[mine], local[mine] = layout.part_of[k][cells[mine]], layout.local_of[k][cells[mine]]
    return part, local


def _cells_of(state, ids):
    """(PyNN population index, cell index in it) of each ID."""
    firsts = np.array([int(p.first_id) for p in state.populations])
    k = np.searchsorted(firsts, ids, side="right") - 1
    return k, np.asarray(ids, dtype=int) - firsts[k] if len(ids) else np.zeros(0, dtype=int)


def build_trial(state, first_step):
    import neuroloop  # here, so that exporting a brain for a scene loads no engine into Python
    compiled, brain = compile_network(state, first_step)
    scene = {"name": "pynn", "brain": brain, "duration_s": LONGEST_S, "seed": int(state.seed),
             "step_ms": state.dt, "video": False}
    trial = neuroloop.load(scene, threads=state.threads, pairs=compiled.pairs)
    compiled.bind(trial)
    return trial, compiled
