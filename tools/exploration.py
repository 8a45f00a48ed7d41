"""What seed 001's learning by exploration (section V-B1) shares between its behaviours: episodes
of a scene run with one motor value each, their sensory state read from traces.csv, and the brain
file whose NEF connection is fitted from the recorded (sensory state, motor value) pairs.
Used by learn_turning.py and learn_passing.py. Needs PyYAML (Debian: python3-yaml).
"""
import csv
import json
import subprocess
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def load_scene(name):
    """scenes/<name> as a dict whose robot files are absolute, so a copy can run from anywhere."""
    scene = yaml.safe_load((ROOT / "scenes" / name).read_text())
    for robot in scene["world"]["robots"]:
        robot["urdf"] = str((ROOT / "scenes" / robot["urdf"]).resolve())
    return scene


def copy_of(scene):
    return json.loads(json.dumps(scene))


def run_episode(neuroloop, scene, tmp, probe, from_ms, to_ms):
    """Runs `scene` (a dict) without video; returns the mean of `probe` over [from_ms, to_ms] and
    summary.json's metrics."""
    path, out = Path(tmp) / "episode.yaml", Path(tmp) / "run"
    path.write_text(yaml.safe_dump(scene, sort_keys=False))
    subprocess.run([neuroloop, "run", str(path), "--no-video", "--out", str(out), "--overwrite"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    metrics = json.loads((out / "summary.json").read_text())["metrics"]
    with open(out / "traces.csv") as f:
        values = [float(r["value"]) for r in csv.DictReader(f) if r["probe"] == probe and from_ms <= float(r["t_ms"]) <= to_ms]
    return sum(values) / len(values), metrics


def rule_brain(comments, sensed, motor, stimulus, decoded, examples):
    """A brain file: ensembles `sensed` → `motor` joined by a connection fitted from `examples`
    [(x, y)] with x, y in [−1, 1]; `stimulus` feeds `sensed`, `decoded` reads `motor` out."""
    xs = ", ".join(f"{x:.3f}" for x, _ in examples)
    ys = ", ".join(f"{y:.3f}" for _, y in examples)
    lines = [f"# {c}" if c else "#" for c in comments]
    lines += [
        "dt_ms: 1",
        "ensembles:",
        f"  - {{name: {sensed}, neurons: 100}}",
        f"  - {{name: {motor}, neurons: 100}}",
        "connections:",
        "  - name: rule",
        f"    from: {sensed}",
        f"    to: {motor}",
        f"    samples: {{x: [{xs}], y: [{ys}]}}",
        "stimuli:",
        f"  - {{name: {stimulus}, target: {sensed}, kind: value}}",
        "record:",
        "  trace_interval_ms: 10",
        "  decoded:",
        f"    - {{name: {sensed}, ensemble: {sensed}}}",
        f"    - {{name: {decoded}, ensemble: {motor}}}",
    ]
    return "\n".join(lines) + "\n"
