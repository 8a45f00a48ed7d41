"""Trials: built from a scene, stepped, read and scripted from Python."""
import collections
import json
import math
import numbers
import os
import shutil
import sys
import tempfile
import weakref

from . import _neuroloop
from .errors import NumericalError


def _whole_number(value, what, least):
    """value as an int of at least `least`, or a ValueError naming the argument."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value) or value < least or int(value) != value:
        raise ValueError(f"{what} must be a whole number of at least {least} (got {value!r})")
    return int(value)

Spikes = collections.namedtuple("Spikes", "t_ms population neuron")
Spikes.__doc__ = """Spikes as spikes.csv has them: times [ms], population index (into Trial.populations)
and neuron index within its population, as NumPy arrays in the order they fired."""
Events = collections.namedtuple("Events", "t_ms source event detail")
Events.__doc__ = "events.csv as columns: times [ms] (NumPy) and lists of strings."


def load(scene, overrides=None, *, out=None, overwrite=False, threads=None, video=None, relative_to=None, pairs=None):
    """Builds a trial from a scene: the path of a scene file, or the scene as a dict.

    overrides    a dict of scene keys to values, applied before the scene is read, e.g.
                 {"duration_s": 5, "seed": 2}; a dotted key names a key inside maps
                 ("world.physics.erp"). Errors in them name the key.
    out          the run directory (must be new or empty, or overwrite=True); by default a
                 temporary one, deleted when the trial is garbage collected
    threads      threads for the trial (default: the hardware threads); results do not depend on it
    video        render video.mp4 (default: when out is given)
    relative_to  for a dict: the file or folder its relative paths are relative to (default: the
                 working directory)
    pairs        {projection name: (pre, post, weight, delay_ms) arrays} for explicit projections
                 written with `pairs: []`: connections made in Python (as the PyNN backend's are),
                 handed over without a text

    Raises InputError, with file, line and column, for what the command line would refuse.
    """
    if threads is not None:
        threads = _whole_number(threads, "threads", 1)
    if isinstance(scene, dict):
        if overrides:
            raise TypeError("overrides apply to scene files: change the dict instead")
        scene = dict(scene)
        name = str(scene.setdefault("name", "scene"))
        folder = os.fspath(relative_to) if relative_to is not None else os.getcwd()
        if os.path.isfile(folder):
            folder = os.path.dirname(folder)
        # JSON is YAML: the scene is read by the same reader as a file, with lines to report
        text = json.dumps(scene, indent=1) + "\n"
        file = os.path.join(folder, name + ".dict.yaml")
    else:
        text, file = "", os.fspath(scene)
        name = os.path.splitext(os.path.basename(file))[0]
    temporary = out is None
    if temporary:
        out = tempfile.mkdtemp(prefix=f"neuroloop-{name}-")
    try:
        core = _neuroloop.build(file, text, json.dumps(overrides) if overrides else "", os.fspath(out), overwrite, threads or 0,
                                (not temporary) if video is None else bool(video), [sys.executable, *sys.argv], pairs or {})
    except BaseException:
        if temporary:
            shutil.rmtree(out, ignore_errors=True)
        raise
    return Trial(core, out if temporary else None)


class Trial:
    """A trial built from a scene; made by load(). Step it, read it, script it, close it.

    Before the first step, transfer functions can be added (Trial.transfer) and cameras watched
    (Trial.watch); between steps, any signal can be read (trial[name]) and a signal nobody else
    writes can be set (trial[name] = value).
    """

    def __init__(self, core, temporary_dir=None):
        self._core = core
        self._summary = None
        self._watched, self._kept = {}, {}
        if temporary_dir is not None:
            weakref.finalize(self, shutil.rmtree, temporary_dir, True)

    # --- running -------------------------------------------------------------------------
    def step(self, n=1):
        """Advances n loop steps (fewer at the end of the trial); returns the steps taken.

        Raises NumericalError when a step fails numerically (trial.failure says the same), and
        RuntimeError once the trial is closed or an error inside a step has ended it."""
        return self._advance(_whole_number(n, "n", 0))

    def run(self, seconds=None):
        """Runs for `seconds` of simulated time (whole loop steps), or to the end; returns self.
        Raises as step() does."""
        if seconds is None:
            n = self._core.n_steps - self._core.steps_done
        else:
            if isinstance(seconds, bool) or not isinstance(seconds, numbers.Real) or not math.isfinite(seconds) or seconds < 0:
                raise ValueError(f"seconds must be a number of at least 0 (got {seconds!r})")
            n = int(math.floor(seconds / self._core.step_s + 1e-9))
        self._advance(n)
        return self

    def _advance(self, n):
        done = self._core.step(n)
        if self._core.failure:
            raise NumericalError(self._core.failure)
        return done

    def close(self):
        """Ends the run (also before its duration, and after a failure) and writes the rest of
        the run directory; returns summary.json as a dict. Closing twice returns the same."""
        if self._summary is None:
            # a trial an error ended inside a step has written its summary already
            if not self._core.finished:
                self._core.finish()
            with open(os.path.join(self.run_dir, "summary.json")) as f:
                self._summary = json.load(f)
        return self._summary

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if not self._core.finished:
            self.close()

    @property
    def summary(self):
        """summary.json once the trial is closed, else None."""
        return self._summary

    @property
    def time(self):
        """Simulated seconds at the end of the last step."""
        return self._core.time_s

    @property
    def steps(self):
        return self._core.steps_done

    @property
    def duration(self):
        """The trial's duration in simulated seconds."""
        return self._core.n_steps * self._core.step_s

    @property
    def done(self):
        """True once the trial has run its duration, failed, or been closed."""
        return self._core.finished or self._core.steps_done >= self._core.n_steps or bool(self._core.failure)

    @property
    def failure(self):
        """What ended the trial before its time: a numerical failure, or an error raised inside a
        step (a transfer function's, Ctrl-C); '' if none."""
        return self._core.failure or self._core.error

    @property
    def run_dir(self):
        return self._core.out_dir

    @property
    def seed(self):
        return self._core.seed

    def __repr__(self):
        return f"<neuroloop.Trial {self._core.describe}; t={self.time:g} s of {self.duration:g} s>"

    # --- signals -------------------------------------------------------------------------
    @property
    def signals(self):
        """The names of the trial's signals."""
        return list(self._core.signal_names)

    def __getitem__(self, name):
        """The signal's value published at the end of the last step."""
        return self._core.read_signal(name)

    def __setitem__(self, name, value):
        """Sets a signal between steps, readable at once. The signal must have no writer but
        Python; a new signal can be made before the first step."""
        self._core.set_signal(name, float(value))

    def wiring(self):
        """The table `neuroloop check --wiring` prints: each channel, its writer, readers and rate,
        Python transfer functions among them."""
        return self._core.wiring

    def writer(self, name):
        """The component that writes the signal, or None."""
        return self._core.signal_writer(name)

    # --- records -------------------------------------------------------------------------
    @property
    def populations(self):
        """Population names, in the order Spikes.population indexes them."""
        return [p[0] for p in self._core.populations]

    def spike_counts(self):
        """Spikes so far per population, as a dict."""
        return dict(zip(self.populations, (int(c) for c in self._core.spike_counts)))

    def spikes(self, population=None):
        """The spikes of recorded populations so far (as in spikes.csv), or of one population."""
        import numpy as np

        step, neuron = self._core.spikes()
        pops = self._core.populations
        firsts = np.array([p[1] for p in pops], dtype=np.int64)
        pop = (np.searchsorted(firsts, neuron, side="right") - 1).astype(np.int64)
        t_ms = step * self._core.dt_ms
        local = neuron.astype(np.int64) - firsts[pop]
        if population is not None:
            names = self.populations
            if population not in names:
                raise KeyError(f"no population {population!r}: one of {', '.join(names)}")
            keep = pop == names.index(population)
            t_ms, pop, local = t_ms[keep], pop[keep], local[keep]
        return Spikes(t_ms, pop, local)

    def events(self):
        """events.csv so far, as columns."""
        t, source, what, detail = self._core.events()
        return Events(t, list(source), list(what), list(detail))

    def traces(self):
        """traces.csv so far: a dict of name → (t_ms, value) NumPy arrays."""
        import numpy as np

        names, t, column, value = self._core.traces()
        order = np.argsort(column, kind="stable")
        bounds = np.searchsorted(column[order], np.arange(len(names) + 1))
        return {n: (t[order[bounds[i]:bounds[i + 1]]], value[order[bounds[i]:bounds[i + 1]]]) for i, n in enumerate(names)}

    # --- cameras -------------------------------------------------------------------------
    def watch(self, *cameras):
        """Keeps each delivered frame of these cameras for frame(), from the first step on
        (call it before); a camera nothing in the scene reads is then rendered too."""
        for c in cameras:
            self._watched[c] = self._core.watch(c)

    def frame(self, camera):
        """The camera's last delivered frame as an H×W×3 uint8 RGB array (black before the
        first), and the simulated second it was taken: (image, t_s)."""
        if camera not in self._watched:
            raise KeyError(f"camera {camera!r} is not watched: call trial.watch({camera!r}) before the first step")
        w = self._watched[camera]
        return self._core.frame(w), self._core.frame_taken_s(w)

    def keep_events(self, *sensors):
        """Keeps every event of these DVS sensors for dvs_events(), from the first step on (call
        it before)."""
        for x in sensors:
            self._kept[x] = self._core.keep_events(x)

    def dvs_events(self, sensor):
        """The sensor's events so far as a NumPy structured array: x, y, t_us, p (+1 on, −1 off)."""
        if sensor not in self._kept:
            raise KeyError(f"sensor {sensor!r}'s events are not kept: call trial.keep_events({sensor!r}) before the first step")
        return self._core.kept_events(self._kept[sensor])

    # --- transfer functions --------------------------------------------------------------
    def transfer(self, rate_hz, reads=(), writes=(), name=None):
        """Decorator: adds a Python transfer function to the stage plan, before the first step.

        The function is called as fn(t_s, *inputs) at `rate_hz` (a whole number of loop steps),
        after the scene's own transfer functions, on what the step published. Each read gives
        one input: a signal's value (float), "spikes.<population>" the spikes of that population
        since the last call (int), "camera.<name>" the camera's last frame (H×W×3 uint8 RGB),
        "events.<sensor>" a DVS sensor's events since the last call (as dvs_events()). It
        returns one value per write (a value for one write, a sequence for several, None to
        write nothing): a signal, or "brain.<population>.<column>" (a number for every neuron,
        or one per neuron), e.g. brain.led.rate_hz of a Poisson source. It is a component of the
        wiring like any other: a second writer of a signal is an InputError.

            @trial.transfer(rate_hz=100, reads=["sense.dvs.alpha_left"], writes=["motor.gait.bias_deg"])
            def steer(t, alpha):
                return 20 * alpha
        """
        def register(fn):
            code = getattr(fn, "__code__", None)
            self._core.add_transfer(fn, name or f"python.{fn.__name__}", float(rate_hz), list(reads), list(writes),
                                    code.co_filename if code else "python", code.co_firstlineno if code else 0)
            for r in reads:
                if r.startswith("camera."):
                    self._watched.setdefault(r[7:], self._core.watch(r[7:]))
                if r.startswith("events."):
                    self._kept.setdefault(r[7:], self._core.keep_events(r[7:]))
            return fn

        return register
