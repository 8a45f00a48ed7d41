"""Seed 001 Fig. 8, semi-autonomous pole climbing: a montage of the run's own video at the start of
each stage, the stages on the path from above, and the height climbed."""
import matplotlib.pyplot as plt
import numpy as np

from .run_dir import after_start, events, metrics, snapshots, stage_starts

TILES_PER_ROW = 5


def climb(run, tr):
    robot = next(k.split(".")[1] for k in tr if k.startswith("world.") and k.endswith(".com.z"))
    t, cx = after_start(tr, f"world.{robot}.com.x")
    _, cy = after_start(tr, f"world.{robot}.com.y")
    _, cz = after_start(tr, f"world.{robot}.com.z")
    t = t / 1000
    stages = stage_starts(events(run))
    colours = plt.cm.tab10(np.arange(len(stages)) % 10)
    rows = max(1, -(-len(stages) // TILES_PER_ROW))
    fig = plt.figure(figsize=(14, 2.6 * rows + 5))
    grid = fig.add_gridspec(rows + 1, 2 * TILES_PER_ROW, height_ratios=[1] * rows + [2])
    tiles = [fig.add_subplot(grid[k // TILES_PER_ROW, 2 * (k % TILES_PER_ROW):2 * (k % TILES_PER_ROW) + 2])
             for k in range(max(1, len(stages)))]
    letters = "abcdefghijklmnopqrstuvwxyz"
    snapshots(tiles, run, [(s, f"({letters[k]}) {name} at {s:.1f} s") for k, (s, name) in enumerate(stages)], "snapshots")
    ax = [fig.add_subplot(grid[rows, :TILES_PER_ROW + 1]), fig.add_subplot(grid[rows, TILES_PER_ROW + 1:])]
    ax[0].plot(tr[f"world.{robot}.pos.x"][1], tr[f"world.{robot}.pos.y"][1], color="0.75", lw=0.6, label="head")
    for k, (start, name) in enumerate(stages):
        end = stages[k + 1][0] if k + 1 < len(stages) else t[-1]
        span = (t >= start) & (t <= end)
        ax[0].plot(cx[span], cy[span], color=colours[k], lw=1.6, label=name)
        ax[1].axvspan(start, end, color=colours[k], alpha=0.15)
        ax[1].text(start, 1.0, name, rotation=90, va="top", fontsize=7, transform=ax[1].get_xaxis_transform())
    leds = {k.split(".")[1] for k in tr if k.endswith(".enabled")}
    for thing in sorted({k.split(".")[1] for k in tr if k.startswith("world.") and k.endswith(".pos.x")} - {robot}):
        px, py = tr[f"world.{thing}.pos.x"][1][0], tr[f"world.{thing}.pos.y"][1][0]
        if thing in leds:
            ax[0].plot(px, py, "*", ms=12, color="tab:red", label=thing)
        else:
            ax[0].plot(px, py, "o", ms=9, mfc="none", color="tab:brown", label=thing)
    ax[0].set_aspect("equal", adjustable="datalim")
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].legend(fontsize=7, ncol=2)
    ax[0].set_title("centre of mass from above, by stage", fontsize=10)
    ax[1].plot(t, cz, color="tab:blue")
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("centre of mass height [m]")
    gained = next((v for k, v in metrics(run).items() if k.endswith(".max") and k.startswith("height")), None)
    ax[1].set_title(f"height gained {gained:.2f} m" if gained is not None else "height", fontsize=10)
    fig.suptitle("Semi-autonomous pole climbing: the run's video at the start of each stage (seed 001, Fig. 8)")
    return fig
