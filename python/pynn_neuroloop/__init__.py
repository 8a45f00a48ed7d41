"""pyNN.neuroloop: PyNN 0.10's API on the NeuroLoop engine.

    import pyNN.neuroloop as sim

The network a script builds is compiled into an engine brain at the first run() and simulated in
process by the `neuroloop` module (clock-driven, at the setup() timestep). What is supported, the
units and where this backend differs from NEST: python/README.md, "PyNN".
"""

import logging
from pyNN import common
from pyNN.common.control import DEFAULT_MAX_DELAY, DEFAULT_TIMESTEP, DEFAULT_MIN_DELAY
from pyNN.connectors import *  # noqa: F401,F403 — PyNN's connectors, as every backend offers them
from pyNN.random import NumpyRNG, RandomDistribution  # noqa: F401
from .random import NativeRNG  # noqa: F401
from pyNN.recording import get_io
from pyNN.standardmodels import StandardCellType
from pyNN import space  # noqa: F401
from . import simulator
from .standardmodels.cells import *  # noqa: F401,F403
from .standardmodels.synapses import *  # noqa: F401,F403
from .standardmodels.electrodes import *  # noqa: F401,F403
from .standardmodels.native import native_cell_type  # noqa: F401
from .populations import Population, PopulationView, Assembly  # noqa: F401
from .projections import Projection

logger = logging.getLogger("PyNN")


def list_standard_models():
    """The StandardCellType classes this backend offers."""
    return [obj.__name__ for obj in globals().values() if isinstance(obj, type) and issubclass(obj, StandardCellType)]


def setup(timestep=DEFAULT_TIMESTEP, min_delay=DEFAULT_MIN_DELAY, **extra_params):
    """Starts a new simulation. Extra parameters: `threads` (the engine's worker threads; results do
    not depend on them), `rng_seed` (the engine's seed for the connections and sources it draws)
    and `engine_connectors` (default True; False draws every connection with PyNN's own code and
    the script's RNG, the same network pyNN.neuron builds)."""
    max_delay = extra_params.get("max_delay", DEFAULT_MAX_DELAY)
    common.setup(timestep, min_delay, **extra_params)
    simulator.state.clear()
    simulator.state.dt = float(timestep)
    simulator.state.min_delay = min_delay if min_delay == "auto" else float(min_delay)
    simulator.state.max_delay = max_delay if max_delay == "auto" else float(max_delay)
    simulator.state.threads = int(extra_params.get("threads", 1))
    # False: every connector runs PyNN's code with the script's RNG, so a random network is the
    # one other backends draw (slower to build); True: the engine draws what it can
    simulator.state.engine_connectors = bool(extra_params.get("engine_connectors", True))
    seeds = extra_params.get("rng_seeds") or [extra_params.get("rng_seed", 1)]
    simulator.state.seed = int(seeds[0])
    return rank()


def end(compatible_output=True):
    """Writes what record(…, filename) asked for and releases the engine."""
    for (population, variables, filename) in simulator.state.write_on_end:
        population.write_data(get_io(filename), variables)
    simulator.state.write_on_end = []


run, run_until = common.build_run(simulator)
run_for = run
reset = common.build_reset(simulator)
initialize = common.initialize
get_current_time, get_time_step, get_min_delay, get_max_delay, num_processes, rank = common.build_state_queries(simulator)
create = common.build_create(Population)
connect = common.build_connect(Projection, FixedProbabilityConnector, StaticSynapse)  # noqa: F405
record = common.build_record(simulator)


def record_v(source, filename):
    return record(["v"], source, filename)


def record_gsyn(source, filename):
    return record(["gsyn_exc", "gsyn_inh"], source, filename)
