"""Projections. Between two whole populations, the usual connectors are the engine's own
connection rules, drawn in C++ when the network is compiled (AllToAll, OneToOne,
FixedProbability, FixedNumberPre without replacement, FixedTotalNumber with replacement), with
constant, uniform or normal weights and delays. Every other case runs PyNN's own connector here,
and the connections it makes go to the engine as an explicit list with their weights and
delays. Either way the connections can be read back (`get`, `save`, `connections`)."""

import numpy as np
from pyNN import common, connectors
from pyNN.random import RandomDistribution
from pyNN.space import Space
from . import simulator


class Connection(common.Connection):
    def __init__(self, projection, k):
        self.projection, self.k = projection, k
        self.presynaptic_index = int(projection._table()[0][k])
        self.postsynaptic_index = int(projection._table()[1][k])

    def _attribute(name):
        def get(self):
            return float(self.projection._table()[self.projection._column(name)][self.k])

        def set(self, value):
            self.projection._materialize()
            self.projection._connections[self.projection._column(name)][self.k] = float(value)
            simulator.state.changed(f"setting a connection's {name}")
        return property(get, set)
    weight, delay = _attribute("weight"), _attribute("delay")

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
        self._pending = None      # collected from PyNN's connector while it runs
        self._connections = None  # [pre index, post index, weight, delay] arrays, once known
        self._ids = None          # (pre ID, post ID) arrays of the same connections
        self._params = {}         # the synapse type's other parameters, an array per name
        self.rule = None          # the engine's rule that draws them; None: the list is given
        native = self.synapse_type.native_parameters
        weight, delay = engine_value(native["weight"]), engine_value(native["delay"])
        others = {k: engine_value(native[k]) for k in native.keys() if k not in ("weight", "delay")}
        rule = engine_rule(connector, self.pre, self.post) if simulator.state.engine_connectors else None
        if rule is not None and weight is not None and delay is not None and \
                all(v is not None and not isinstance(v, dict) for v in others.values()):
            self.rule = dict(rule, weight=weight, delay=delay)
            self._constants = others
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
        self._pending = None
        join = lambda parts: np.concatenate(parts) if parts else np.zeros(0)
        self._ids = (join(pre_ids).astype(int), join(post_ids).astype(int))
        self._params = {name: join(parts) for name, parts in others.items()}
        index = lambda cells, ids: np.asarray(cells.id_to_index(ids) if ids.size else [], dtype=int)
        self._connections = [index(self.pre, self._ids[0]), index(self.post, self._ids[1]), join(weights), join(delays)]

    def _connect_here(self):
        """Draws the connections with PyNN's connector instead of the engine's rule."""
        self.rule = None
        self._pending = ([], [], [], [], {})
        self._connector.connect(self)
        self._finish_pending()

    def _materialize(self):
        """From here on the projection is its list of connections (to set them, or to carry them
        into a rebuilt network as they are now)."""
        table = self._table()
        if self.rule is not None:
            self._ids = (table[0] + int(self.pre.first_id), table[1] + int(self.post.first_id))
            self._params = {name: np.full(table[0].size, value) for name, value in self._constants.items()}
            self.rule = None

    # the connections, read back from the engine where it drew them, with the weights plasticity
    # has given them
    def _table(self):
        state = simulator.state
        if self._connections is None:
            if state.trial is None:
                state.ensure_compiled()  # which may draw them here, where the engine cannot
            if self._connections is None:
                self._connections = state.compiled.connections(self)
        elif self._plastic() and state.trial is not None and not state.dirty and id(self) in state.compiled.projection_index:
            self._connections[2] = state.compiled.connections(self)[2] if self.rule is not None \
                else state.compiled.weights(self, self._ids)
        return self._connections

    def _plastic(self):
        return getattr(self.synapse_type, "timing_dependence", None) is not None

    def _values(self, name):
        name = name[:-1] if name in ("weights", "delays") else name
        if name in ("presynaptic_index", "postsynaptic_index", "weight", "delay"):
            return self._table()[self._column(name)]
        if self.rule is not None:
            return np.full(len(self), self._constants.get(name, np.nan))
        return self._params.get(name, np.full(len(self), np.nan))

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
        columns = [self._values(n) for n in names]
        return [tuple(row) for row in np.column_stack(columns).tolist()] if columns and len(self) else []

    def _get_attributes_as_arrays(self, names, multiple_synapses="sum"):
        pre, post = self._table()[0], self._table()[1]
        op = Projection.MULTI_SYNAPSE_OPERATIONS[multiple_synapses]
        out = []
        for name in names:
            array = np.full((self.pre.size, self.post.size), np.nan)
            for i, j, v in zip(pre, post, self._values(name)):
                array[i, j] = v if np.isnan(array[i, j]) else op(array[i, j], v)
            out.append(array)
        return out

    def _set_attributes(self, parameter_space):
        self._materialize()
        pre, post = self._connections[0], self._connections[1]
        for name in parameter_space.keys():
            lazy = parameter_space[name]
            lazy.shape = (self.pre.size, self.post.size)
            full = np.broadcast_to(np.asarray(lazy.evaluate(simplify=False), dtype=float), lazy.shape)
            values = full[pre, post] if pre.size else np.zeros(0)
            if name in ("weight", "delay"):
                self._connections[self._column(name)] = np.broadcast_to(values, pre.shape).astype(float).copy()
            else:
                self._params[name] = np.broadcast_to(values, pre.shape).astype(float).copy()
        simulator.state.changed("setting synaptic parameters")
