"""How PyNN's populations lie in the engine's. An engine population shares one model, so its
parameters are one set of values; a PyNN population whose cells differ in a model parameter
(tau_m drawn from a distribution, say) becomes one engine population per distinct set, its
"parts". Values that the engine keeps per neuron (i_offset as stimuli, spike times, a source's
rate, initial state) do not split a population."""

import re

import numpy as np

PER_CELL = ("i_offset", "spike_times", "start", "duration")


def rate_parameter(celltype):
    return getattr(celltype, "rate_parameter", "rate")


def model_parameters(celltype):
    per_cell = PER_CELL + (rate_parameter(celltype),)
    return [n for n in celltype.default_parameters if n not in per_cell]


def engine_name(label, k, taken):
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", label or "") or f"population{k}"
    if name[0] == "." or name in taken:
        name = f"p{k}_{name.lstrip('.')}"
    taken.add(name)
    return name


class Layout:
    """parts[k]: (engine name, parameter values, cell indices) of PyNN population k;
    part_of[k], local_of[k]: each cell's part and index within it."""

    def __init__(self, populations):
        self.parts, self.part_of, self.local_of = [], [], []
        taken = set()
        for k, p in enumerate(populations):
            name = engine_name(p.label, k, taken)
            names = model_parameters(p.celltype)
            columns = [np.asarray(p._parameters[n], dtype=float) for n in names]
            rows = np.column_stack(columns) if columns else np.zeros((p.size, 0))
            groups, part_of = np.unique(rows, axis=0, return_inverse=True)
            part_of = part_of.reshape(-1)
            parts = []
            for g, values in enumerate(groups):
                cells = np.flatnonzero(part_of == g)
                part_name = name if len(groups) == 1 else engine_name(f"{name}_{g}", k, taken)
                parts.append((part_name, dict(zip(names, values.tolist())), cells))
            local = np.zeros(p.size, dtype=int)
            for _name, _values, cells in parts:
                local[cells] = np.arange(cells.size)
            self.parts.append(parts)
            self.part_of.append(part_of)
            self.local_of.append(local)

    def split(self, k):
        return len(self.parts[k]) > 1

    def by_part(self, k, indices):
        """The cells `indices` of population k as {part: local indices}."""
        indices = np.asarray(indices, dtype=int)
        out = {}
        for g in np.unique(self.part_of[k][indices]) if indices.size else []:
            mine = indices[self.part_of[k][indices] == g]
            out[int(g)] = self.local_of[k][mine]
        return out
