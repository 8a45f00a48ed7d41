#!/usr/bin/python3
"""What the neuroloop Python module costs against the engine alone, measured side by side.

    bench/python_overhead.py [--repeats 5]

(a) A Python transfer function in the loop. scenes/snake_slither.yaml for 20 simulated seconds
    on one thread without video, twice: with its built-in `steer` (the expression
    "30 * sense.dvs.centroid_x" at 100 Hz), and with `steer` removed and a Python transfer
    function doing the same at 100 Hz. Compared: the run's loop wall time (summary.json
    run_wall_s, from Trial.close()). Target: Python / built-in ≤ 1.05.
(b) Spikes as arrays. scenes/coba.yaml for 1 s (4000 neurons), with a run directory: the time
    for trial.spikes() against pandas.read_csv of the same trial's spikes.csv. Target: the CSV
    takes ≥ 10× as long.

Repeats are interleaved, (a)'s two variants in alternating order, so that background load hits
each alike; medians are reported. Prints a table with the targets; exits 1 if one is missed.
Run it alone on the machine (other benchmarks take /tmp/neuroloop-build.lock for that).
"""
import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import pandas
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))  # this checkout's module, without setting PYTHONPATH
import neuroloop  # noqa: E402

SLITHER = ROOT / "scenes" / "snake_slither.yaml"
COBA = ROOT / "scenes" / "coba.yaml"
GAIN = 30  # the built-in steer's expression, "30 * sense.dvs.centroid_x"


def slither(python_steering):
    """(loop wall time [s], reach.reached_s) of 20 s of snake_slither."""
    scene = yaml.safe_load(SLITHER.read_text())
    scene["duration_s"] = 20
    if python_steering:
        scene["transfer_functions"] = [tf for tf in scene["transfer_functions"] if tf["name"] != "steer"]
    trial = neuroloop.load(scene, relative_to=SLITHER, threads=1, video=False)
    if python_steering:
        @trial.transfer(rate_hz=100, reads=["sense.dvs.centroid_x"], writes=["motor.gait.bias_deg"])
        def steer(t, x):
            return GAIN * x
    s = trial.run().close()
    return s["run_wall_s"], s["metrics"]["reach.reached_s"]


def coba_spikes():
    """(seconds for trial.spikes(), seconds for pandas.read_csv of spikes.csv, spikes)."""
    with tempfile.TemporaryDirectory() as out:
        trial = neuroloop.load(COBA, {"duration_s": 1}, out=Path(out) / "run", video=False)
        trial.run().close()
        t0 = time.perf_counter()
        arrays = trial.spikes()
        t1 = time.perf_counter()
        frame = pandas.read_csv(Path(trial.run_dir) / "spikes.csv")
        t2 = time.perf_counter()
    if len(frame) != len(arrays.t_ms):
        sys.exit(f"spikes.csv has {len(frame)} rows, trial.spikes() {len(arrays.t_ms)}")
    return t1 - t0, t2 - t1, len(frame)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeats", type=int, default=5)
    a = p.parse_args()
    builtin, python, arrays, csv = [], [], [], []
    for k in range(a.repeats):
        for py in ((False, True) if k % 2 == 0 else (True, False)):
            wall, reached = slither(py)
            (python if py else builtin).append(wall)
            print(f"[{k + 1}/{a.repeats}] snake_slither, {'Python' if py else 'built-in'} steer: "
                  f"{wall:.3f} s (reached at {reached:.2f} s)", file=sys.stderr, flush=True)
        t_arrays, t_csv, n = coba_spikes()
        arrays.append(t_arrays)
        csv.append(t_csv)
        print(f"[{k + 1}/{a.repeats}] COBA 1 s, {n} spikes: arrays {1e3 * t_arrays:.2f} ms, "
              f"spikes.csv {1e3 * t_csv:.2f} ms", file=sys.stderr, flush=True)
    med = statistics.median
    steer_ratio = med(python) / med(builtin)
    read_ratio = med(csv) / med(arrays)
    rows = [
        ("snake_slither 20 s, built-in steer: loop wall", f"{med(builtin):.3f} s", "", None),
        ("snake_slither 20 s, Python steer: loop wall", f"{med(python):.3f} s", "", None),
        ("Python / built-in", f"{steer_ratio:.3f}", "<= 1.05", steer_ratio <= 1.05),
        ("COBA 1 s spikes: trial.spikes()", f"{1e3 * med(arrays):.2f} ms", "", None),
        ("COBA 1 s spikes: pandas.read_csv", f"{1e3 * med(csv):.2f} ms", "", None),
        ("read_csv / spikes()", f"{read_ratio:.1f}x", ">= 10x", read_ratio >= 10),
    ]
    print(f"median of {a.repeats}")
    print(f"{'measure':<46} {'value':>10} {'target':>8}  result")
    for name, value, target, ok in rows:
        print(f"{name:<46} {value:>10} {target:>8}  {'' if ok is None else 'pass' if ok else 'FAIL'}")
    sys.exit(0 if steer_ratio <= 1.05 and read_ratio >= 10 else 1)


if __name__ == "__main__":
    main()
