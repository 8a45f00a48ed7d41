#!/usr/bin/python3
"""Figures of a run directory, in the style of the seed papers' figures.

    tools/plot_run.py pursuit RUN_DIR    # seed 001 Fig. 7c, d: target and eye per frequency, the brain's spikes
    tools/plot_run.py headturn RUN_DIR   # seed 001 Fig. 3c: ratios, decoded inputs, motor, command
    tools/plot_run.py vnr_dog RUN_DIR    # seed 000 Figs. 4 and 3: snapshots per cue, Gabor responses, columns, behaviour
    tools/plot_run.py learning RUN_DIR   # reward learning: response per trial, learned weights
    tools/plot_run.py path RUN_DIR       # a robot's path toward an LED, seen from above, and its distance
    tools/plot_run.py climb RUN_DIR      # seed 001 Fig. 8: a video montage per stage, the stages from above, the height
    tools/plot_run.py gait RUN_DIR       # seed 001 Fig. 6: the CPG output of every joint, its parameters, the path
    tools/plot_run.py passing RUN_DIR    # seed 001 V-B1: the pass between two poles, the amplitude the rule chose
    tools/plot_run.py microcircuit RUN_DIR  # Potjans & Diesmann 2014: raster per layer, rates and ISI CV against the published

Writes RUN_DIR/figure.png. Scenes name their figure with `figure:`, so `neuroloop run` draws it.
Needs numpy, matplotlib and PyYAML (Debian: python3-numpy, python3-matplotlib, python3-yaml), and
ffmpeg for the snapshots from video.mp4.
"""
import os
import sys
from pathlib import Path

from figures.dog import learning, vnr_dog
from figures.microcircuit import microcircuit
from figures.run_dir import traces
from figures.snake_climb import climb
from figures.snake_locomotion import gait, passing, path
from figures.snake_nef import headturn, pursuit

figures = {"pursuit": pursuit, "headturn": headturn, "vnr_dog": vnr_dog, "learning": learning, "path": path, "climb": climb, "gait": gait, "passing": passing, "microcircuit": microcircuit}


DPI = 110  # legible at this resolution


def draw(kind, run):
    """The figure of a run directory, as a matplotlib Figure laid out as figure.png is saved."""
    fig = figures[kind](run, traces(run))
    fig.set_dpi(DPI)
    fig.tight_layout()
    return fig


def scene_figure(run):
    """The figure the run's own scene names, read from its copy of the scene."""
    import json

    import yaml

    try:
        scene = next(i for i in json.loads((run / "summary.json").read_text())["inputs"] if i["role"] == "scene")
        return yaml.safe_load((run / scene["copy"]).read_text()).get("figure")
    except (StopIteration, KeyError, OSError, AttributeError, ValueError, yaml.YAMLError):
        return None


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return
    if len(sys.argv) != 3 or sys.argv[1] not in figures:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    kind, run = sys.argv[1], Path(sys.argv[2])
    if not (run / "summary.json").is_file():
        sys.exit(f"plot_run: {run} is not a run directory (no summary.json)")
    try:
        fig = draw(kind, run)
    except (StopIteration, KeyError, IndexError, ValueError, FileNotFoundError) as e:
        # a figure of another experiment: its signals or files are not in this run
        own = scene_figure(run)
        hint = f"; its scene's figure is '{own}'" if own else ""
        sys.exit(f"plot_run: a '{kind}' figure needs what this run did not record ({type(e).__name__}: {e}){hint}")
    save_in_run(fig, run, "figure.png")
    print(f"figure → {run / 'figure.png'}")


def save_in_run(fig, run, name):
    """Saves fig as run/name as the engine writes its files: a new name.part in the run folder
    (opened once, not through a link; the .part not through one either), renamed into place, so
    a link planted at the name is replaced, never written through."""
    folder = os.open(run, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW)
    try:
        part = name + ".part"
        fd = os.open(part, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o666, dir_fd=folder)
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, dpi=DPI, format="png")
        os.replace(part, name, src_dir_fd=folder, dst_dir_fd=folder)
    finally:
        os.close(folder)


if __name__ == "__main__":
    main()
