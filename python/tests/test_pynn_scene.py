"""The closed loop with a PyNN brain: scenes/snake_braitenberg.yaml's snake turns to the red
screen, wherever the screen stands, through `neuroloop run` and its run directory."""

import csv
import re
import statistics

import pytest

from conftest import ROOT, run_cli


def bearing_of(run_dir):
    series = [(float(r["t_ms"]), float(r["value"])) for r in csv.DictReader(open(run_dir / "traces.csv"))
              if r["probe"] == "braitenberg.bearing_deg"]
    return [v for t, v in series if 0 < t < 200][0], [v for t, v in series if t > 10000]


def placed(y, yaw_deg):
    """The shipped scene with the screen at (2.5, y), its paths made absolute."""
    text = (ROOT / "scenes" / "snake_braitenberg.yaml").read_text()
    text = text.replace("../", str(ROOT) + "/")
    text = text.replace("xyz_m: [2.5, 1.4, 0.45], yaw_deg: -30", f"xyz_m: [2.5, {y}, 0.45], yaw_deg: {yaw_deg}")
    return re.sub(r"\(1\.4 - world", f"({y} - world", text)


@pytest.mark.parametrize("y,yaw,seed", [(1.4, -30, 1), (-1.4, 30, 2), (0.9, -20, 3)])
def test_the_snake_turns_to_the_red_screen(tmp_path, y, yaw, seed):
    scene = tmp_path / "snake_braitenberg.yaml"
    scene.write_text(placed(y, yaw))
    done = run_cli("run", scene, "--out", tmp_path / "run", "--no-video", "--set", f"{{seed: {seed}}}")
    assert done.returncode == 0, done.stderr
    start, late = bearing_of(tmp_path / "run")
    assert abs(start) > 15  # the screen starts well off the heading
    # at 2.5 m the 1.2 m screen spans ±13°: the snake aims within it, its head swinging with the gait
    assert abs(statistics.mean(late)) < 8 and max(abs(v) for v in late) < 20, (start, statistics.mean(late))
