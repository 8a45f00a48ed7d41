"""NativeRNG: PyNN's sign that the simulator's own generator draws. The engine draws connections
and its sources from counter-based streams of the setup seed; values PyNN evaluates itself
(parameters, initial values) are drawn here with NumPy from the NativeRNG's seed."""

from pyNN import random


class NativeRNG(random.NativeRNG, random.NumpyRNG):
    def __init__(self, seed=None, parallel_safe=True):
        random.NumpyRNG.__init__(self, seed=seed, parallel_safe=parallel_safe)

    def next(self, n=None, distribution=None, parameters=None, mask=None):
        return random.NumpyRNG.next(self, n, distribution, parameters, mask)
