"""Projections. Between two whole populations, the usual connectors are the engine's own
connection rules, drawn in C++ when the network is compiled (AllToAll, OneToOne,
FixedProbability, FixedNumberPre without replacement, FixedTotalNumber with replacement), with
constant, uniform or normal weights and delays. Every other case runs PyNN's own connector here,
and the connections it makes go to the engine as an explicit list with their weights and
delays. Either way the connections can be read back (`get`, `save`, `connections`)."""

import numpy as np
from pyNN import common, connectors, errors
from pyNN.random import RandomDistribution
from pyNN.space import Space
from . import simulator


class Connection(common.Connection):
    def __init__(self, projection, k):
        self.projection, self.k = projection, k
        self.presynaptic_index = int(projection._table()[0][k])
        self.postsynaptic_index = int(projection._table()[1][k])

    def _get(name):
        return property(lambda self: float(self.projection._table()[self.projection._column(name)][self.k]))
    weight, delay = _get("weight"), _get("delay")

    def as_tuple(self, *names):
        return tuple(getattr(self, n) for n in names)


def engine_value(value):
    """A constant or a uniform or normal RandomDistribution as the engine's distribution, else None."""
    base = getattr(value, "base_value", value)
    if getattr(value, "operations", None):
        return None
    if isinstance(base, (int, float, np.floating, np.integer)) and not isinstance(base, bool):
        return float(base)
    if isinstance(base, RandomDistribution) and base.name in ("uniform", "normal"):
        a, b = base.parameters.get("low", base.parameters.get("mu")), base.parameters.get("high", base.parameters.get("sigma"))
        return {base.name: [float(a), float(b)]}
    return None


def engine_rule(connector, pre, post):
    """The engine's rule for `connector` between two whole populations, or None."""
    if not (isinstance(pre, simulator_population()) and isinstance(post, simulator_population())):
        return None
    same = pre is post
    allow = getattr(connector, "allow_self_connections", True)
    if allow not in (True, False):
        return None
    rule = {"allow_self": bool(allow) or not same}
    kind = type(connector)
    if kind is connectors.AllToAllConnector:
        return dict(rule, rule="all_to_all")
    if kind is connectors.OneToOneConnector:
        return {"rule": "one_to_one"}
    if kind is connectors.FixedProbabilityConnector:
        return dict(rule, rule="fixed_probability", p=connector.p_connect)
    if kind is connectors.FixedNumberPreConnector and not connector.with_replacement and isinstance(connector.n, (int, np.integer)):
        return dict(rule, rule="fixed_indegree", indegree=int(connector.n))
    if kind is connectors.FixedTotalNumberConnector and connector.with_replacement:
        return dict(rule, rule="fixed_total_number", n_synapses=int(connector.n))
    return None


def simulator_population():
    from .populations import Population
    return Population


class Projection(common.Projection):
    __doc__ = common.Projection.__doc__
    _simulator = simulator

    @staticmethod
    def _static_synapse_class():
        from .standardmodels.synapses import StaticSynapse
        return StaticSynapse()

    def __init__(self, presynaptic_population, postsynaptic_population, connector, synapse_type=None, source=None,
                 receptor_type=None, space=Space(), label=None):
        common.Projection.__init__(self, presynaptic_population, postsynaptic_population, connector, synapse_type,
                                   source, receptor_type, space, label)
        simulator.state.changed("creating a projection")
        self._pending = None      # collected from PyNN's connector: pre ids, post ids, weights, delays
        self._connections = None  # (pre index, post index, weight, delay) arrays, once known
        self.rule = None
        native = self.synapse_type.native_parameters
        weight, delay = engine_value(native["weight"]), engine_value(native["delay"])
        others = {k: native[k] for k in native.keys() if k not in ("weight", "delay")}
        constant_others = all(engine_value(v) is not None and not isinstance(engine_value(v), dict) for v in others.values())
        rule = engine_rule(connector, self.pre, self.post)
        if rule is not None and weight is not None and delay is not None and constant_others:
            self.rule = dict(rule, weight=weight, delay=delay)
            self.synapse_parameters = {k: engine_value(v) for k, v in others.items()}
        else:
            self._pending = ([], [], [], [], {})
            connector.connect(self)
            self._finish_pending()
        simulator.state.projections.append(self)

    def _convergent_connect(self, presynaptic_indices, postsynaptic_index, **connection_parameters):
        pre_ids, post_ids, weights, delays, others = self._pending
        n = len(presynaptic_indices)
        if n == 0:
            return
        pre_ids.append(np.asarray(self.pre.all_cells[presynaptic_indices], dtype=int))
        post_ids.append(np.full(n, int(self.post.all_cells[postsynaptic_index])))
        for name, values in connection_parameters.items():
            column = np.broadcast_to(np.asarray(values, dtype=float), (n,)).copy()
            (weights if name == "weight" else delays if name == "delay" else others.setdefault(name, [])).append(column)

    def _finish_pending(self):
        pre_ids, post_ids, weights, delays, others = self._pending
        join = lambda parts: np.concatenate(parts) if parts else np.zeros(0)
        self._pending = (join(pre_ids).astype(int), join(post_ids).astype(int), join(weights), join(delays))
        self.synapse_parameters = {}
        for name, parts in others.items():
            values = np.unique(join(parts))
            if values.size > 1:
                raise errors.InvalidParameterValueError(
                    f"pyNN.neuroloop takes one value of '{name}' per projection (the engine's short-term and STDP "
                    f"parameters are a projection's), got {values.size} different ones")
            self.synapse_parameters[name] = float(values[0]) if values.size else None
        pre_index = np.asarray(self.pre.id_to_index(self._pending[0]) if self._pending[0].size else [], dtype=int)
        post_index = np.asarray(self.post.id_to_index(self._pending[1]) if self._pending[1].size else [], dtype=int)
        self._connections = [pre_index, post_index, self._pending[2], self._pending[3]]

    # the connections, read back from the engine where it drew them
    def _table(self):
        if self._connections is None:
            simulator.state.ensure_compiled()
            self._connections = simulator.state.compiled.connections(self)
        return self._connections

    def _column(self, name):
        return {"presynaptic_index": 0, "postsynaptic_index": 1, "weight": 2, "delay": 3}[name]

    def __len__(self):
        return int(self._table()[0].size)

    def __getitem__(self, i):
        return Connection(self, i)

    @property
    def connections(self):
        for k in range(len(self)):
            yield Connection(self, k)

    def _get_attributes_as_list(self, names):
        table = self._table()
        columns = [table[self._column(n)] if n in ("presynaptic_index", "postsynaptic_index", "weight", "delay")
                   else np.full(len(self), self.synapse_parameters.get(n, np.nan)) for n in names]
        return [tuple(row) for row in np.column_stack(columns).tolist()] if columns else []

    def _get_attributes_as_arrays(self, names, multiple_synapses="sum"):
        pre, post = self._table()[0], self._table()[1]
        out = []
        for name in names:
            name = name[:-1] if name.endswith("s") and name[:-1] in ("weight", "delay") else name
            values = self._table()[self._column(name)] if name in ("weight", "delay") else np.full(len(self), self.synapse_parameters.get(name, np.nan))
            array = np.full((self.pre.size, self.post.size), np.nan)
            op = Projection.MULTI_SYNAPSE_OPERATIONS[multiple_synapses]
            for i, j, v in zip(pre, post, values):
                array[i, j] = v if np.isnan(array[i, j]) else op(array[i, j], v)
            out.append(array)
        return out

    def set(self, **attributes):
        raise NotImplementedError("Projection.set is not yet available in pyNN.neuroloop: weights are set "
                                  "through the synapse type when the projection is made")
