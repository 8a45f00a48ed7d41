#!/usr/bin/python3
"""Soak test: run a long trial and record the process's resident memory against simulated time.

    tools/soak.py [--scene scenes/vnr_dog.yaml] [--minutes 60] [--out runs/soak]

The trial runs without video on a pseudo-terminal, so its progress line gives the simulated time;
resident memory (VmRSS) is read from /proc every half second. Prints RSS at 1, 10 and 60 simulated
minutes (those within the run) and its drift after the first minute, and writes soak.csv and
soak.png into the run directory. Exits 1 when memory after the first minute grows by more than 1 %.
"""
import argparse
import csv
import os
import pty
import re
import select
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROGRESS = re.compile(rb"\] ([0-9.]+)/([0-9.]+) s")


def rss_mb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="scenes/vnr_dog.yaml")
    ap.add_argument("--minutes", type=float, default=60)
    ap.add_argument("--out", default="runs/soak")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "neuroloop"))
    a = ap.parse_args()

    out_dir = os.path.join(ROOT, a.out)
    for mine in ("soak.csv", "soak.png"):  # --overwrite keeps files a run did not write
        if os.path.exists(os.path.join(out_dir, mine)):
            os.remove(os.path.join(out_dir, mine))
    cmd = [a.binary, "run", a.scene, "--no-video", "--duration-s", str(a.minutes * 60), "--out", a.out, "--overwrite"]
    master, slave = pty.openpty()
    proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=slave, cwd=ROOT)
    os.close(slave)
    samples, sim_s, pending, next_sample = [], 0.0, b"", 0.0
    while proc.poll() is None:
        ready, _, _ = select.select([master], [], [], 0.1)
        if ready:
            try:
                pending += os.read(master, 4096)
            except OSError:
                break
            found = PROGRESS.findall(pending)
            if found:
                sim_s = float(found[-1][0])
            pending = pending[-256:]
        # the trial's memory only: not the figure drawn after its last step
        if time.monotonic() >= next_sample and 0 < sim_s < a.minutes * 60:
            try:
                samples.append((sim_s, rss_mb(proc.pid)))
            except OSError:
                break
            next_sample = time.monotonic() + 0.5
    if proc.wait() != 0:
        sys.exit(f"soak: the run failed with exit status {proc.returncode}")

    with open(os.path.join(out_dir, "soak.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["sim_s", "rss_mb"])
        w.writerows(samples)

    def at(minute):
        return min(samples, key=lambda s: abs(s[0] - 60 * minute))[1]

    after_first = [r for t, r in samples if t >= 60]
    for minute in (1, 10, 60):
        if minute * 60 <= a.minutes * 60:
            print(f"RSS at {minute:>2} simulated min: {at(minute):8.1f} MB")
    drift = (max(after_first) - at(1)) / at(1) * 100 if after_first else float("nan")
    print(f"largest growth after the first minute: {drift:+.2f} %  ({len(samples)} samples)")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot([t / 60 for t, _ in samples], [r for _, r in samples])
    ax.set_xlabel("simulated time (min)")
    ax.set_ylabel("resident memory (MB)")
    ax.set_title(f"soak: {os.path.basename(a.scene)}, {a.minutes:g} simulated min, no video")
    ax.set_ylim(0, 1.1 * max(r for _, r in samples))
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "soak.png"), dpi=100)
    sys.exit(1 if drift > 1 else 0)


if __name__ == "__main__":
    main()
