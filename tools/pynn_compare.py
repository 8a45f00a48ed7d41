#!/usr/bin/env python3
"""Runs one PyNN script, unchanged, on two backends (default neuroloop and neuron) and compares
what it recorded: spike times cell by cell for small populations, and population rate and ISI CV
for larger ones, plus the script's wall time on each.

    tools/pynn_compare.py [--against neuron] [--seeds 1,2,3] [--cells 20] SCRIPT.py [-- SCRIPT ARGS]

The script is run as `python3 SCRIPT.py BACKEND ARGS` (PyNN's examples' style, through
pyNN.utility.get_simulator), or with `import pyNN.<backend> as sim` replaced by the backend
asked for; its data is taken from every population that recorded spikes, when it calls
sim.end() (or when it finishes). pyNN.neuron needs its mechanisms: tools/pynn_neuron_mechanisms.sh.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

RUNNER = r"""
import json, re, runpy, sys, importlib
backend, script, out, seed = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
sys.path.insert(0, sys.argv[5]); import pynn_path
sim = importlib.import_module("pyNN." + backend)
captured = {}
def capture():
    for recorder in list(sim.simulator.state.recorders):
        p = recorder.population
        if not any(recorder.recorded.values()):
            continue
        segment = p.get_data().segments[-1]
        captured.setdefault(p.label, [[float(t) for t in st.magnitude] for st in segment.spiketrains])
        for signal in segment.analogsignals:
            if signal.name == "v":
                captured.setdefault("v:" + p.label, signal.magnitude.T.tolist())
    captured["__t__"] = float(sim.get_current_time())
original_end = sim.end
def end(*a, **k):
    capture()
    return original_end(*a, **k)
sim.end = end
original_setup = sim.setup
def setup(*a, **k):
    if backend == "neuroloop":  # the engine's own draws from the run's seed too
        k.setdefault("rng_seed", seed)
    return original_setup(*a, **k)
sim.setup = setup
from pyNN import random as _random
_numpy_init = _random.NumpyRNG.__init__
def _seeded(self, *a, **k):  # an unseeded NumpyRNG draws from the run's seed
    if not a and k.get("seed") is None:
        k["seed"] = seed
    _numpy_init(self, *a, **k)
_random.NumpyRNG.__init__ = _seeded
sys.argv = [script, backend] + sys.argv[6:]
source = open(script).read()
source = re.sub(r"import\s+pyNN\.\w+\s+as\s+sim", f"import pyNN.{backend} as sim", source)
try:
    exec(compile(source, script, "exec"), {"__name__": "__main__", "__file__": script})
finally:
    if not captured:
        try:
            capture()
        except Exception:
            pass
    json.dump(captured, open(out, "w"))
"""


def run(backend, script, seed, extra, python):
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "spikes.json")
        started = time.perf_counter()
        done = subprocess.run([python, "-c", RUNNER, backend, os.path.abspath(script), out, str(seed),
                               os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"), *extra],
                              cwd=folder, capture_output=True, text=True)
        wall = time.perf_counter() - started
        if done.returncode != 0 or not os.path.exists(out):
            sys.exit(f"{backend}: the script failed:\n{done.stderr[-3000:]}")
        return json.load(open(out)), wall


def cv(trains):
    isis = [np.diff(t) for t in trains if len(t) > 2]
    values = [i.std() / i.mean() for i in isis if i.mean() > 0]
    return float(np.mean(values)) if values else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("script")
    parser.add_argument("--backend", default="neuroloop")
    parser.add_argument("--against", default="neuron")
    parser.add_argument("--seeds", type=lambda s: [int(x) for x in s.split(",")], default=[1], help="comma-separated, e.g. 1,2,3")
    parser.add_argument("--cells", type=int, default=20, help="populations up to this size are compared cell by cell")
    parser.add_argument("--python", default="/usr/bin/python3")
    parser.add_argument("extra", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    extra = args.extra[1:] if args.extra[:1] == ["--"] else args.extra
    rows, walls = {}, {args.backend: [], args.against: []}
    for seed in args.seeds:
        a, wa = run(args.backend, args.script, seed, extra, args.python)
        b, wb = run(args.against, args.script, seed, extra, args.python)
        walls[args.backend].append(wa)
        walls[args.against].append(wb)
        t = a.pop("__t__", 0) or 1.0
        b.pop("__t__", None)
        for label in sorted(set(a) & set(b)):
            rows.setdefault(label, []).append((a[label], b[label], t))
    print(f"{'population':24} {'cells':>5}  {args.backend} vs {args.against}")
    for label, runs in rows.items():
        if label.startswith("v:"):
            x, y, _t = runs[0]
            n = min(len(x[0]), len(y[0])) if x and y else 0
            worst = max(float(np.max(np.abs(np.array(p[:n]) - np.array(q[:n])))) for p, q in zip(x, y)) if n else float("nan")
            print(f"{label:24} {len(x):5}  v: largest difference {worst:.3f} mV over {n} samples")
            continue
        n = len(runs[0][0])
        if n <= args.cells and len(args.seeds) == 1:
            x, y, _t = runs[0]
            worst, counts = 0.0, []
            for p, q in zip(x, y):
                counts.append(f"{len(p)}/{len(q)}")
                k = min(len(p), len(q))
                if k:
                    worst = max(worst, float(np.max(np.abs(np.array(p[:k]) - np.array(q[:k])))))
            same = all(c.split("/")[0] == c.split("/")[1] for c in counts)
            print(f"{label:24} {n:5}  spikes {'equal in number' if same else 'differ: ' + ' '.join(counts)}, "
                  f"largest time difference {worst:.3f} ms")
        if not any(map(len, runs[0][0] + runs[0][1])):
            continue
        ra = np.mean([sum(map(len, x)) / max(1, len(x)) / (t / 1000) for x, _y, t in runs])
        rb = np.mean([sum(map(len, y)) / max(1, len(y)) / (t / 1000) for _x, y, t in runs])
        ca, cb = np.nanmean([cv(x) for x, _y, _t in runs]), np.nanmean([cv(y) for _x, y, _t in runs])
        print(f"{'':24} {'':5}  rate {ra:.3f} vs {rb:.3f} Hz ({100 * (ra - rb) / rb if rb else float('nan'):+.1f} %), "
              f"ISI CV {ca:.3f} vs {cb:.3f} ({ca - cb:+.3f})")
    wa, wb = np.median(walls[args.backend]), np.median(walls[args.against])
    print(f"wall time (median of {len(args.seeds)}): {args.backend} {wa:.2f} s, {args.against} {wb:.2f} s, ratio {wb / wa:.1f}x")


if __name__ == "__main__":
    main()
