#!/usr/bin/env python3
"""Films a robot file as NeuroLoop reads it: the robot held where it stands, then each movable
joint in turn swung out and back (as far as its limits let it), so a user sees at once whether a
URDF or SDF came in right — meshes upright and in place, joints turning about the right axes.

    tools/robot_gallery.py ROBOT [--out DIR] [--seconds-per-joint S] [--amplitude-deg A] [--xyz X Y Z]

ROBOT is a .urdf or .sdf file, a Gazebo model folder, or a URI (model://pioneer2dx,
package://name/urdf/r.urdf) found through the usual paths (GAZEBO_MODEL_PATH, ROS_PACKAGE_PATH,
…). The run directory holds video.mp4, and events.csv says which joint moves when.
"""
import argparse
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import neuroloop  # noqa: E402


def scene(model, xyz, duration_s, video):
    return {
        "duration_s": duration_s,
        "video": video,
        "world": {"robots": [{"name": "robot", "model": model, "fixed_base": True, "xyz_m": list(xyz)}]},
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("robot", help="a .urdf or .sdf file, a Gazebo model folder, or a model:// or package:// URI")
    ap.add_argument("--out", help="run directory (default runs/gallery-<robot>)")
    ap.add_argument("--seconds-per-joint", type=float, default=2.0)
    ap.add_argument("--amplitude-deg", type=float, default=60.0, help="how far each joint swings each way (rad-like for prismatic: m = deg/57.3)")
    ap.add_argument("--xyz", type=float, nargs=3, default=(0, 0, 0.5), metavar=("X", "Y", "Z"), help="where the robot is held (m)")
    a = ap.parse_args()
    model = a.robot if "://" in a.robot else os.path.abspath(a.robot)
    name = os.path.basename(os.path.normpath(a.robot.split("://")[-1])).split(".")[0] or "robot"
    out = a.out or os.path.join("runs", f"gallery-{name}")

    with tempfile.TemporaryDirectory() as probe_dir:
        probe = neuroloop.load(scene(model, a.xyz, 0.001, False), out=probe_dir, overwrite=True)
        joints = [s[len("cmd.robot."):] for s in probe.signals if s.startswith("cmd.robot.")]
        probe.close()
    hold_s, swing_s = 1.0, a.seconds_per_joint
    trial = neuroloop.load(scene(model, a.xyz, hold_s + swing_s * max(1, len(joints)), True), out=out, overwrite=True)
    amplitude = math.radians(a.amplitude_deg)
    print(f"{a.robot}: {len(joints)} movable joints: {', '.join(joints) or 'none'}")
    while not trial.done:
        k = int((trial.time - hold_s) // swing_s) if trial.time >= hold_s else -1
        for i, j in enumerate(joints):
            phase = (trial.time - hold_s - i * swing_s) / swing_s
            trial[f"cmd.robot.{j}"] = amplitude * math.sin(2 * math.pi * phase) if i == k else 0.0
        trial.step()
    summary = trial.close()
    print(f"{summary['status']}: {out}/video.mp4")
    return 0 if summary["status"] == "completed" else 1


if __name__ == "__main__":
    sys.exit(main())
