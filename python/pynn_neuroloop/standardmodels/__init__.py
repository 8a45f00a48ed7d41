"""PyNN's standard models on the engine: cell types, synapse types, current sources."""

from pyNN import errors
from pyNN.standardmodels import build_translations


def identity_translations(cls):
    """PyNN's names and units kept as the native ones; `engine()` converts when compiling."""
    return build_translations(*[(name, name) for name in cls.default_parameters])


class AsPyNN:
    """A backend class that keeps its PyNN model's docs, names and units: mixed in before the
    PyNN class (`class IF_cond_exp(AsPyNN, cells.IF_cond_exp)`), it takes that class's __doc__ and
    identity translations, so that `engine()` alone says how the model runs here."""

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        pynn = next(base for base in cls.__mro__[1:] if base.__module__.startswith("pyNN.standardmodels"))
        cls.__doc__ = pynn.__doc__
        cls.translations = identity_translations(pynn)


def unavailable(cls, why):
    """`cls` as a type that refuses to be made, saying why (PyNN's NoModelAvailableError)."""
    class Unavailable(cls):
        __doc__ = cls.__doc__

        def __init__(self, *args, **kwargs):
            raise errors.NoModelAvailableError(f"{cls.__name__} is not available in pyNN.neuroloop: {why}")
    Unavailable.__name__ = Unavailable.__qualname__ = cls.__name__
    return Unavailable
