"""Short runs of the shipped scenes through `neuroloop run`, whose `figure:` key draws figure.png,
and the means to read what each figure drew: its matplotlib Figure (tools/plot_run.py's draw) and
its PNG, panel by panel."""
import os
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("NEUROLOOP_BINARY", str(REPO / "build" / "neuroloop"))
sys.path.insert(0, str(REPO / "tools"))

import plot_run  # noqa: E402


@pytest.fixture(scope="session")
def run_scene(tmp_path_factory):
    """scene, simulated seconds -> its run directory, each run once per session."""
    runs = {}

    def run(scene, duration_s):
        if (scene, duration_s) not in runs:
            out = tmp_path_factory.mktemp(scene) / "run"
            r = subprocess.run([BINARY, "run", str(REPO / "scenes" / f"{scene}.yaml"), "--duration-s", str(duration_s),
                                "--threads", "1", "--out", str(out)], capture_output=True, text=True, timeout=120)
            assert r.returncode == 0, r.stdout + r.stderr
            assert "figure script failed" not in r.stderr, r.stderr
            runs[scene, duration_s] = out
        return runs[scene, duration_s]

    return run


def drawn(kind, run):
    """The figure plot_run.py draws for the run, laid out as it was saved into figure.png."""
    fig = plot_run.draw(kind, run)
    fig.canvas.draw()
    return fig


def empty_panels(fig, png):
    """The titles (or ylabels) of the axes whose region in the saved PNG holds nothing but the
    background: no curve, raster, bar or image inside its frame."""
    image = plt.imread(png)[..., :3]
    height = image.shape[0]
    assert (image.shape[1], height) == tuple(round(x) for x in fig.canvas.get_width_height()), "figure.png is not this layout"
    empty = []
    for ax in fig.axes:
        if not ax.get_visible() or ax.get_label() == "<colorbar>" or not ax.axison and not ax.images:
            continue
        box = ax.get_window_extent()
        x0, x1 = int(box.x0) + 4, int(box.x1) - 4
        y0, y1 = height - int(box.y1) + 4, height - int(box.y0) - 4
        inside = image[y0:y1, x0:x1]
        if np.mean(np.any(np.abs(inside - 1.0) > 0.1, axis=-1)) < 0.002:
            empty.append(ax.get_title() or ax.get_ylabel() or "untitled")
    return empty


def lines_of(ax):
    return [(np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float)) for ln in ax.get_lines()]


def has_line(ax, x, y):
    """Whether the axes draws exactly this curve (up to float noise)."""
    return any(len(lx) == len(x) and np.allclose(lx, x) and np.allclose(ly, y, atol=1e-9) for lx, ly in lines_of(ax))
