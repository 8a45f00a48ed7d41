"""The errors NeuroLoop raises, as its command line reports them."""


class InputError(ValueError):
    """Bad input: a scene, brain or argument that cannot be used.

    ``str(e)`` reads ``file:line:col: what is wrong (expected …)``, as the command line prints
    it; ``file``, ``line`` and ``col`` locate it (``line`` and ``col`` are 0 where the value is in
    no file, such as an override).
    """

    def __init__(self, message, file="", line=0, col=0):
        super().__init__(message)
        self.file, self.line, self.col = file, line, col


class NumericalError(ArithmeticError):
    """A state became NaN or diverged; the message names the neuron, body or channel and the time."""
