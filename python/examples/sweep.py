#!/usr/bin/python3
"""A parameter sweep in processes: how the NeuroSnake's steering gain decides whether it reaches the LED.

    python/examples/sweep.py [--gains 0 10 30] [--seeds 1 2] [--duration-s 30] [--workers N] [--out table.csv]

scenes/snake_slither.yaml steers with a transfer function `steer`, the expression
"30 * sense.dvs.centroid_x" (the turning bias in degrees from where the LED's events fall in
the DVS field). Each trial here is that scene loaded as a dict with the gain 30 replaced and
the seed and duration set, run without video on one thread. The default duration is the
scene's 30 s: slithering at about 4 cm/s, the snake needs over 20 s to reach the LED. Trials
run in a pool of worker processes (concurrent.futures.ProcessPoolExecutor, one worker per core
by default), so they share nothing, not even the GIL. A line is printed as each trial
finishes, then the table, sorted by gain and seed, and with --out also written as CSV:

    gain       the steering gain [deg per unit of centroid]
    seed       the scene's seed
    reached_s  when the head first came within 0.15 m of the LED (the `reach` goal's
               reached_s metric; -1: not within the duration)
    closest_m  the smallest head-to-LED distance of the trial (the goal's `min` metric)

The same pattern sweeps any scene key: change the dict in `scene_for`, or pass overrides to
neuroloop.load for a scene file.
"""
import argparse
import concurrent.futures
import csv
import os
import sys
import time
from pathlib import Path

import yaml

PYTHON = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(PYTHON))  # this checkout's module, without setting PYTHONPATH
import neuroloop  # noqa: E402

SCENE = PYTHON.parent / "scenes" / "snake_slither.yaml"
COLUMNS = ["gain", "seed", "reached_s", "closest_m"]


def scene_for(gain, seed, duration_s):
    scene = yaml.safe_load(SCENE.read_text())
    scene.update(seed=seed, duration_s=duration_s)
    for tf in scene["transfer_functions"]:
        if tf["name"] == "steer":
            tf["expression"] = f"{gain:g} * sense.dvs.centroid_x"
    return scene


def trial(gain, seed, duration_s):
    """One trial, in a worker process: its row of the table and its wall time."""
    start = time.perf_counter()
    t = neuroloop.load(scene_for(gain, seed, duration_s), relative_to=SCENE, threads=1, video=False)
    metrics = t.run().close()["metrics"]
    row = dict(gain=gain, seed=seed, reached_s=metrics["reach.reached_s"], closest_m=metrics["reach.min"])
    return row, time.perf_counter() - start


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--gains", type=float, nargs="+", default=[0, 10, 30])
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    p.add_argument("--duration-s", type=float, default=30)
    p.add_argument("--workers", type=int, default=os.cpu_count())
    p.add_argument("--out", help="write the table as CSV here too")
    a = p.parse_args()
    jobs = [(g, s) for g in a.gains for s in a.seeds]
    rows = []
    with concurrent.futures.ProcessPoolExecutor(max_workers=a.workers) as pool:
        futures = [pool.submit(trial, g, s, a.duration_s) for g, s in jobs]
        for n, f in enumerate(concurrent.futures.as_completed(futures), 1):
            row, wall = f.result()
            rows.append(row)
            outcome = f"reached at {row['reached_s']:.2f} s" if row["reached_s"] >= 0 else "not reached"
            print(f"[{n}/{len(jobs)}] gain {row['gain']:g}, seed {row['seed']}: {outcome}, "
                  f"closest {row['closest_m']:.3f} m ({wall:.1f} s)", flush=True)
    rows.sort(key=lambda r: (r["gain"], r["seed"]))
    print(f"\n{'gain':>6} {'seed':>5} {'reached_s':>10} {'closest_m':>10}")
    for r in rows:
        print(f"{r['gain']:>6g} {r['seed']:>5d} {r['reached_s']:>10.2f} {r['closest_m']:>10.3f}")
    if a.out:
        with open(a.out, "w", newline="") as f:
            w = csv.DictWriter(f, COLUMNS)
            w.writeheader()
            w.writerows(rows)
        print(f"→ {a.out}")


if __name__ == "__main__":
    main()
