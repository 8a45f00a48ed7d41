#!/usr/bin/python3
"""What publishing a scene's ROS 2 topics costs, measured side by side.

    bench/ros2_overhead.py [--scene vnr_dog.yaml] [--repeats 5]

The scene as fast as possible (no --realtime), plain and with --ros2 (its default topics: /clock,
joint states, /tf and each robot camera's image at 50 Hz) while a peer process
(tests/ros2/ros2_peer) subscribes to them all, as rviz2 or `ros2 bag record` would. Compared:
summary.json's run_wall_s, medians of interleaved repeats. Target: with ROS 2 ≤ 1.05 × plain.
Exits 1 if it is missed. Run it alone on the machine.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
BINARY = os.environ.get("NEUROLOOP_BINARY", str(REPO / "build" / "neuroloop"))
PEER = os.environ.get("NEUROLOOP_ROS2_PEER", str(REPO / "build" / "tests" / "ros2_peer"))


def one(scene, tmp, k, ros2):
    out = Path(tmp) / f"{'ros2' if ros2 else 'plain'}-{k}"
    peer = None
    args = [BINARY, "run", str(REPO / "scenes" / scene), "--out", str(out)]
    if ros2:
        domain = str(150 + k % 50)
        # the robot and camera names of vnr_dog; another scene's are given with --robot/--camera
        peer = subprocess.Popen([PEER, "listen", domain, "30", A.robot, str(out) + "-peer.csv", A.camera])
        args += ["--ros2", "--set", f"{{ros2: {{domain_id: {domain}}}}}"]
    r = subprocess.run(args, capture_output=True, text=True, timeout=900)
    if peer:
        peer.kill()
        peer.wait()
    if r.returncode != 0:
        sys.exit(f"{scene} exited {r.returncode}: {r.stderr}")
    s = json.loads((out / "summary.json").read_text())
    return s["run_wall_s"], (s.get("ros2") or {}).get("published", 0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="vnr_dog.yaml")
    ap.add_argument("--robot", default="dog")
    ap.add_argument("--camera", default="nose")
    ap.add_argument("--repeats", type=int, default=5)
    global A
    A = ap.parse_args()
    rows = {False: [], True: []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(A.repeats):
            for ros2 in ((False, True) if k % 2 == 0 else (True, False)):
                rows[ros2].append(one(A.scene, tmp, k, ros2))
    plain = statistics.median(w for w, _ in rows[False])
    ros2 = statistics.median(w for w, _ in rows[True])
    print(f"{A.scene}, as fast as possible, {A.repeats} runs each, interleaved")
    print(f"  plain run wall times [s]: {[round(w, 3) for w, _ in rows[False]]}")
    print(f"  --ros2 with a subscriber: {[round(w, 3) for w, _ in rows[True]]}, samples published {[n for _, n in rows[True]]}")
    print(f"  medians {plain:.3f} s and {ros2:.3f} s: {ros2 / plain:.3f} x (target ≤ 1.05)")
    return 0 if ros2 / plain <= 1.05 else 1


if __name__ == "__main__":
    sys.exit(main())
