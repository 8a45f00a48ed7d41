"""tools/robot_gallery.py films a robot file's joints in turn: on a two-joint URDF written here,
each joint swings out in its own slot while the other holds, and the film shows the arm move."""
import csv
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]

LINK = ('<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
        '<visual><origin xyz="0 0 0.15"/><geometry><box size="0.05 0.05 0.3"/></geometry>'
        '<material name="red"><color rgba="0.9 0.1 0.1 1"/></material></visual>')
URDF = f"""<robot name="arm">
  <link name="base">{LINK}</link><link name="upper">{LINK}</link><link name="lower">{LINK}</link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/><origin xyz="0 0 0.3"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="50" velocity="5"/></joint>
</robot>
"""


def frame(video, t):
    raw = subprocess.run(["ffmpeg", "-loglevel", "error", "-ss", str(t), "-i", str(video), "-frames:v", "1", "-f", "rawvideo",
                          "-pix_fmt", "gray", "-s", "160x120", "-"], check=True, capture_output=True).stdout
    return np.frombuffer(raw, np.uint8).astype(float)


def test_each_joint_swings_in_its_own_slot_and_the_film_shows_it(tmp_path):
    robot = tmp_path / "arm.urdf"
    robot.write_text(URDF)
    out = tmp_path / "run"
    done = subprocess.run([sys.executable, str(ROOT / "tools/robot_gallery.py"), str(robot), "--out", str(out), "--seconds-per-joint", "1",
                           "--amplitude-deg", "60"], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    angle = {"shoulder": [], "elbow": []}
    for row in csv.DictReader(open(out / "traces.csv")):
        for j in angle:
            if row["probe"] == f"world.robot.{j}.angle":
                angle[j].append((float(row["t_ms"]) / 1000, float(row["value"])))
    peak = {j: max(abs(v) for t, v in a if lo <= t < lo + 1) for j, a, lo in (("shoulder", angle["shoulder"], 1), ("elbow", angle["elbow"], 2))}
    still = {j: max(abs(v) for t, v in a if t < 1 or t >= hi) for j, a, hi in (("shoulder", angle["shoulder"], 2.2), ("elbow", angle["elbow"], 3.2))}
    assert peak["shoulder"] > 0.9, peak   # 60° swing, unlimited
    assert 0.4 < peak["elbow"] <= 0.52, peak  # held by its 0.5 rad limit
    assert still["shoulder"] < 0.05 and still["elbow"] < 0.05, still
    held, swung = frame(out / "video.mp4", 0.5), frame(out / "video.mp4", 1.25)
    assert np.abs(held - swung).mean() > 0.5, "the film does not show the arm move"
