"""What a run directory holds, read for the figures: traces, events, spikes, summary and video frames."""
import csv
import fractions
import functools
import io
import json
import math
import subprocess
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def traces(run):
    """probe -> (t_ms array, value array)"""
    rows = defaultdict(list)
    with open(run / "traces.csv") as f:
        for r in csv.DictReader(f):
            rows[r["probe"]].append((float(r["t_ms"]), float(r["value"])))
    return {k: (np.array([t for t, _ in v]), np.array([x for _, x in v])) for k, v in rows.items()}


def after_start(tr, key):
    """A trace without its first sample, which the recorder takes before the first world step and
    transfer function ran (a robot's centre of mass at the origin, a transfer output at 0); a run
    too short for a second sample keeps it, so its figure still draws."""
    t, v = tr[key]
    return (t[1:], v[1:]) if len(t) > 1 else (t, v)


def events(run):
    with open(run / "events.csv") as f:
        return list(csv.DictReader(f))


def spikes(run):
    """population -> ([t_ms], [neuron])"""
    by_pop = defaultdict(lambda: ([], []))
    with open(run / "spikes.csv") as f:
        for r in csv.DictReader(f):
            t, n = by_pop[r["population"]]
            t.append(float(r["t_ms"]))
            n.append(int(r["neuron"]))
    return by_pop


def summary(run):
    return json.loads((run / "summary.json").read_text())


def metrics(run):
    return summary(run)["metrics"]


def scene(run):
    """The scene as the run read it (its copy under inputs/), for what traces.csv does not hold."""
    copy = next(i["copy"] for i in summary(run)["inputs"] if i["role"] == "scene")
    return yaml.safe_load((run / copy).read_text())


def behaviour_spans(ev, end_s):
    """(start_s, end_s, name) of each sequence a motion program played."""
    starts = [(float(e["t_ms"]) / 1000, e["detail"]) for e in ev if e["event"] == "sequence"]
    return [(t0, t1, n) for (t0, n), t1 in zip(starts, [t for t, _ in starts[1:]] + [end_s])]


def stage_starts(ev):
    """(start_s, stage) of each stage a stages transfer function entered, in order."""
    return [(float(e["t_ms"]) / 1000, e["detail"]) for e in ev if e["event"] == "stage"]


@functools.lru_cache
def video_timing(run):
    """(first frame's simulated time [s], frames per second) of the run's video.mp4, or None when
    the run has none."""
    video = summary(run).get("video") or {}
    if not (run / "video.mp4").exists() or video.get("frames", 0) == 0:
        return None
    rate = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=r_frame_rate",
                           "-of", "csv=p=0", str(run / "video.mp4")], capture_output=True, text=True, check=True).stdout
    return video.get("start_s", 0.0), float(fractions.Fraction(rate.strip()))


def frame_time(run, t_s):
    """The simulated time shown by the video's last frame at or before t_s (its first frame's time
    when t_s is earlier): what a snapshot taken at t_s shows."""
    timing = video_timing(run)
    if timing is None:
        return t_s
    start, fps = timing
    return start + max(0, math.floor((t_s - start) * fps + 1e-6)) / fps


def video_frame(run, t_s):
    """The frame of the run's video.mp4 that frame_time(run, t_s) names (an RGB array), or None when
    the run has no video."""
    timing = video_timing(run)
    if timing is None:
        return None
    start, fps = timing
    seek = max(0.0, frame_time(run, t_s) - start - 0.25 / fps)  # ffmpeg keeps the first frame at or after it
    png = subprocess.run(["ffmpeg", "-v", "error", "-ss", f"{seek:.4f}", "-i", str(run / "video.mp4"), "-frames:v", "1",
                          "-f", "image2pipe", "-vcodec", "png", "-"], capture_output=True, check=True).stdout
    return plt.imread(io.BytesIO(png), format="png") if png else None


def snapshots(axes, run, moments, what):
    """One video frame per (t_s, caption) in its own axes; without a video each axes says so."""
    for ax, (t, caption) in zip(axes, moments):
        frame = video_frame(run, t)
        if frame is None:
            ax.text(0.5, 0.5, f"no video.mp4 in the run:\nno {what}", ha="center", va="center", fontsize=9, transform=ax.transAxes)
        else:
            ax.imshow(frame)
        ax.set_title(caption, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])


def raster(ax, sp, populations):
    """The populations' spikes in one axes, stacked bottom up; a small population gets a row label
    per neuron, a large one a label at its middle."""
    base, ticks = 0, []
    for k, p in enumerate(populations):
        t, n = sp.get(p, ([], []))
        size = max(n) + 1 if n else 1
        ax.plot(np.array(t) / 1000, np.array(n) + base, "|", ms=4 if size <= 10 else 1.5, mew=0.6,
                color=plt.cm.tab10(k % 10))
        if size <= 10:
            ticks += [(base + i, f"{p}[{i}]" if size > 1 else p) for i in range(size)]
        else:
            ticks.append((base + (size - 1) / 2, f"{p} (0–{size - 1})"))
        base += size + (1 if size > 10 else 0)
    ax.set_yticks([y for y, _ in ticks], [n for _, n in ticks], fontsize=7)
    ax.set_ylim(-0.7, base - 0.3)
    ax.set_ylabel("neuron")
