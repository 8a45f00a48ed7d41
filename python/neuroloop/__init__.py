"""NeuroLoop from Python: build, step and script closed-loop neurorobotics trials.

    import neuroloop
    trial = neuroloop.load("scenes/vnr_dog.yaml", overrides={"duration_s": 5, "seed": 2})
    trial.run(1.0)                      # simulated seconds
    print(trial.time, trial["world.dog.pos.z"])
    spikes = trial.spikes()             # NumPy arrays: t_ms, population, neuron
    trial.close()                       # ends the run: summary.json, raster.png, video.mp4

A scene is a YAML file or the same content as a dict. ``Trial.transfer`` adds Python transfer
functions to the trial's stage plan; ``Trial[name]`` reads and writes signals between steps.
Errors in scenes raise ``InputError`` with the file, line and column the command line reports.
See python/README.md.
"""
from .errors import InputError, NumericalError
from .trial import Events, Spikes, Trial, load

__all__ = ["load", "Trial", "Spikes", "Events", "InputError", "NumericalError"]
