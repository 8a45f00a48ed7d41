"""A trial's ROS 2 topics, seen by a peer process written on Cyclone DDS alone (tests/ros2/
ros2_peer.cpp, as a ROS 2 node on rmw_cyclonedds would be): what /clock, /dog/joint_states and /tf
carry against the run directory, joint commands from the peer moving the dog, a flood of bad
commands dropped and counted, and the wire format (DDS topic and type names, QoS, and a sample's
bytes) against the ROS 2 type mapping."""
import csv
import json
import os
import pathlib
import struct
import subprocess
import time

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("NEUROLOOP_BINARY", str(REPO / "build" / "neuroloop"))
PEER = os.environ.get("NEUROLOOP_ROS2_PEER", str(REPO / "build" / "tests" / "ros2_peer"))
SCENE = REPO / "tests" / "ros2" / "dog_still.yaml"


def domain():
    """A domain of this test's own, so that tests run side by side do not hear each other."""
    return 100 + (os.getpid() + time.monotonic_ns()) % 100


def run_trial(out, d, seconds, *extra):
    return subprocess.run([BINARY, "run", str(SCENE), "--realtime", "--no-video", "--duration-s", str(seconds), "--set", f"{{ros2: {{domain_id: {d}, rate_hz: 100}}}}",
                           "--out", str(out), *extra], capture_output=True, text=True, timeout=120)


def traces(run_dir):
    """{t_ms: {signal: value}} of traces.csv (one row per signal and time)."""
    out = {}
    with open(run_dir / "traces.csv", newline="") as f:
        for r in csv.DictReader(f):
            out.setdefault(round(float(r["t_ms"])), {})[r["probe"]] = r["value"]
    return out


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    """One trial of 5 s with a listening peer and, from 1.5 s on, a commanding one."""
    tmp = tmp_path_factory.mktemp("ros2")
    d = domain()
    listen = subprocess.Popen([PEER, "listen", str(d), "6", "dog", str(tmp / "peer.csv")])
    discover = subprocess.Popen([PEER, "discover", str(d), "4", str(tmp / "discovered.csv")])
    command = subprocess.Popen(["sh", "-c", f"sleep 2; exec {PEER} command {d} 2.5 dog tail_pan=0.6 head_pan=-0.4"], stdout=subprocess.PIPE, text=True)
    trial = run_trial(tmp / "run", d, 5)
    for p in (listen, discover, command):
        p.wait(timeout=30)
    assert trial.returncode == 0, trial.stderr
    rows = [line.rstrip("\n").split(",") for line in open(tmp / "peer.csv")]
    return tmp, rows


def test_the_clock_is_the_trials_simulated_time(session):
    tmp, rows = session
    stamps = [int(r[1]) for r in rows if r[0] == "clock"]
    assert len(stamps) > 300, len(stamps)
    assert stamps == sorted(stamps) and len(set(stamps)) == len(stamps)
    # 100 Hz in simulated time: every 10 ms, and the first step's end (1 ms)
    assert all(s % 10_000_000 == 0 or s == 1_000_000 for s in stamps), stamps[:5]
    assert stamps[-1] <= 5_000_000_000


def test_joint_states_are_the_traced_joint_angles(session):
    tmp, rows = session
    t = traces(tmp / "run")
    checked = 0
    for r in rows:
        if r[0] != "joint_states":
            continue
        ms = int(r[1]) / 1e6
        if ms not in t:
            continue
        for field in r[2:]:
            name, q, v = field.split("=")
            traced = t[ms][f"world.dog.{name}.angle"]
            # traces.csv keeps 9 significant digits
            assert float(q) == pytest.approx(float(traced), rel=1e-8, abs=1e-9), (ms, name)
            assert float(v) == pytest.approx(float(t[ms][f"world.dog.{name}.velocity"]), rel=1e-8, abs=1e-9), (ms, name)
            checked += 1
    assert checked > 300 * 18


def test_tf_has_every_link_in_the_world_frame(session):
    tmp, rows = session
    tf = [r for r in rows if r[0] == "tf"]
    assert tf and all(r[2] == "20" and r[3] == "world" and r[4] == "dog/body" for r in tf)
    t = traces(tmp / "run")
    for r in tf[5::50]:
        ms = int(r[1]) / 1e6
        if ms in t:
            # the body's pose, as the world published it at that step
            assert float(r[7]) == pytest.approx(float(t[ms]["world.dog.pos.z"]), abs=0.02)


def test_the_imu_is_the_traced_imu(session):
    import math
    tmp, rows = session
    t = traces(tmp / "run")
    imu = [r for r in rows if r[0] == "imu" and int(r[1]) / 1e6 in t]
    assert len(imu) > 300
    for r in imu[::40]:
        ms = int(r[1]) / 1e6
        assert r[2] == "dog/body"
        qx, qy, qz, qw, wz, az = map(float, r[3:])
        assert math.isclose(qx * qx + qy * qy + qz * qz + qw * qw, 1, abs_tol=1e-9)
        roll = math.atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy))
        assert roll == pytest.approx(float(t[ms]["world.dog.imu.roll"]), abs=1e-6)
        assert wz == pytest.approx(float(t[ms]["world.dog.imu.wz"]), rel=1e-6, abs=1e-8)
        assert az == pytest.approx(float(t[ms]["world.dog.imu.az"]), rel=1e-6, abs=1e-8)


def test_commands_from_the_peer_move_the_joints(session):
    tmp, rows = session
    t = traces(tmp / "run")
    end = t[max(t)]
    # position control (kp 50) holds the commanded angles within its steady error
    assert float(end["world.dog.tail_pan.angle"]) == pytest.approx(0.6, abs=0.05)
    assert float(end["world.dog.head_pan.angle"]) == pytest.approx(-0.4, abs=0.05)
    assert abs(float(t[300]["world.dog.tail_pan.angle"])) < 0.05, "moved before any command was sent"
    summary = json.loads((tmp / "run" / "summary.json").read_text())
    assert summary["ros2"]["commands_taken"] > 50 and summary["ros2"]["commands_dropped"] == 0


def test_names_and_qos_are_those_of_ros2(session):
    tmp, _ = session
    found = {tuple(line.strip().split(",")) for line in open(tmp / "discovered.csv")}
    # ROS 2 maps topic /x to rt/x and pkg/msg/T to pkg::msg::dds_::T_ (design.ros2.org, "Topic and
    # Service name mapping to DDS"; rosidl_generator_dds_idl); rmw_qos_profile_default is
    # reliable, volatile, keep last 10; tf2_ros's broadcaster keeps 100; rclcpp's /clock depth 1
    for row in [("writer", "rt/clock", "rosgraph_msgs::msg::dds_::Clock_", "reliable", "volatile", "keep_last", "1"),
                ("writer", "rt/tf", "tf2_msgs::msg::dds_::TFMessage_", "reliable", "volatile", "keep_last", "100"),
                ("writer", "rt/dog/joint_states", "sensor_msgs::msg::dds_::JointState_", "reliable", "volatile", "keep_last", "10"),
                ("writer", "rt/dog/imu", "sensor_msgs::msg::dds_::Imu_", "reliable", "volatile", "keep_last", "10"),
                ("writer", "rt/world/dog/body/touch", "std_msgs::msg::dds_::Float64_", "reliable", "volatile", "keep_last", "10"),
                ("reader", "rt/dog/joint_commands", "std_msgs::msg::dds_::Float64MultiArray_", "reliable", "volatile", "keep_last", "10")]:
        assert row in found, (row, found)


class Cdr:
    """XCDR1 little endian as DDS-XTypes 1.3 §7.4.3 defines it and rmw_cyclonedds writes it: the
    encapsulation header CDR_LE (00 01 00 00), then each primitive aligned to its size from the
    start of the data after the header; a string is its length with the NUL, its bytes and the
    NUL; a sequence its element count, then the elements."""

    def __init__(self):
        self.b = bytearray()

    def align(self, n):
        self.b += b"\0" * (-len(self.b) % n)

    def put(self, fmt, x):
        size = struct.calcsize("<" + fmt)
        self.align(size)
        self.b += struct.pack("<" + fmt, x)

    def string(self, s):
        self.put("I", len(s) + 1)
        self.b += s.encode() + b"\0"

    def bytes(self):
        return b"\x00\x01\x00\x00" + bytes(self.b)


def test_a_samples_bytes_are_those_ros2_writes(session):
    _, rows = session
    raw = {r[1]: bytes.fromhex(r[2]) for r in rows if r[0] == "bytes"}
    first_clock = next(int(r[1]) for r in rows if r[0] == "clock")
    c = Cdr()
    c.put("i", first_clock // 1_000_000_000), c.put("I", first_clock % 1_000_000_000)
    assert raw["clock"] == c.bytes()
    state = next(r for r in rows if r[0] == "joint_states")
    stamp, fields = int(state[1]), [f.split("=") for f in state[2:]]
    j = Cdr()
    j.put("i", stamp // 1_000_000_000), j.put("I", stamp % 1_000_000_000), j.string("")  # header: stamp, frame_id
    j.put("I", len(fields))
    for name, _, _ in fields:
        j.string(name)
    for column in (1, 2):
        j.put("I", len(fields))
        for f in fields:
            j.put("d", float(f[column]))
    j.put("I", 0)  # effort: none measured
    assert raw["joint_states"] == j.bytes()


def test_a_flood_of_bad_commands_is_dropped_and_counted(tmp_path):
    d = domain()
    flood = subprocess.Popen(["sh", "-c", f"sleep 1; exec {PEER} flood {d} 2 dog"], stdout=subprocess.PIPE, text=True)
    trial = run_trial(tmp_path / "run", d, 4)
    out, _ = flood.communicate(timeout=30)
    assert trial.returncode == 0, trial.stderr
    sent = int(out.split()[1])
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    r = summary["ros2"]
    assert sent > 5000, sent  # thousands a second
    assert r["commands_dropped"] > 1000 and r["commands_taken"] > 100, r
    # the loop kept to the wall clock while it came
    assert summary["real_time_factor"] == pytest.approx(1, abs=0.05)
    assert summary["status"] == "completed"


def test_a_trial_without_ros2_loads_no_dds(tmp_path):
    # the bridge's DDS side is a plugin: a run without the section must not map it, nor Cyclone DDS
    p = subprocess.Popen([BINARY, "run", str(SCENE), "--realtime", "--no-video", "--duration-s", "3", "--set", "{ros2: false}", "--out", str(tmp_path / "plain")],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    maps = open(f"/proc/{p.pid}/maps").read()
    p.communicate(timeout=60)
    assert "libneuroloop_ros2" not in maps and "libddsc" not in maps
    d = domain()
    q = subprocess.Popen([BINARY, "run", str(SCENE), "--realtime", "--no-video", "--duration-s", "3", "--set", f"{{ros2: {{domain_id: {d}}}}}", "--out", str(tmp_path / "ros2")],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    maps = open(f"/proc/{q.pid}/maps").read()
    q.communicate(timeout=60)
    assert "libneuroloop_ros2" in maps and "libddsc" in maps


def test_a_camera_frame_goes_out_as_its_image(tmp_path):
    # the nose camera reads a picture the test draws, so the frame its sensors get is known pixel for pixel
    import numpy as np
    from PIL import Image
    rng = np.random.default_rng(3)
    picture = np.kron(rng.integers(0, 256, (6, 8, 3), dtype=np.uint8), np.ones((8, 8, 1), np.uint8))  # 48 x 64 blocks
    Image.fromarray(picture).save(tmp_path / "seen.png")
    # as an uncompressed video, which the camera reads without loss
    subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-i", str(tmp_path / "seen.png"), "-vcodec", "rawvideo", "-pix_fmt", "bgr24", "-f", "avi",
                    str(tmp_path / "seen.avi")], check=True)
    d = domain()
    listen = subprocess.Popen([PEER, "listen", str(d), "4", "dog", str(tmp_path / "peer.csv"), "nose"])
    trial = run_trial(tmp_path / "run", d, 3, "--camera", f"nose={tmp_path / 'seen.avi'}")
    listen.wait(timeout=30)
    assert trial.returncode == 0, trial.stderr
    rows = [line.rstrip("\n").split(",") for line in open(tmp_path / "peer.csv")]
    images = [r for r in rows if r[0] == "image"]
    assert len(images) >= 20, len(images)  # 10 a second
    assert all(r[2:] == ["64", "48", "rgb8", "192", "dog/nose_camera"] for r in images), images[0]
    assert all(int(r[1]) % 100_000_000 == 0 for r in images), "stamped when the 10 Hz camera took them"
    info = next(r for r in rows if r[0] == "camera_info")
    f = 32 / np.tan(np.radians(30))
    assert [float(x) for x in info[4:]] == pytest.approx([f, 31.5, 23.5])
    got = np.asarray(Image.open(str(tmp_path / "peer.csv") + ".ppm"))
    assert got.shape == picture.shape and (got == picture).all()


def test_a_camera_reads_a_ros2_image_topic(tmp_path):
    import numpy as np
    from PIL import Image
    d = domain()
    # a peer camera publishes; the trial's nose camera reads it and, being on ROS 2 itself, republishes what its sensors got
    listen = subprocess.Popen([PEER, "listen", str(d), "5", "dog", str(tmp_path / "peer.csv"), "nose"])
    camera = subprocess.Popen(["sh", "-c", f"sleep 0.5; exec {PEER} images {d} 3 /peer/image_raw 64 48"], stdout=subprocess.PIPE, text=True)
    trial = run_trial(tmp_path / "run", d, 4, "--camera", "nose=ros2:/peer/image_raw")
    listen.wait(timeout=30)
    camera.communicate(timeout=30)
    assert trial.returncode == 0, trial.stderr
    x, y = np.meshgrid(np.arange(64), np.arange(48))
    expected = np.stack([(7 * x + 13 * y + 50 * c) % 256 for c in range(3)], axis=-1).astype(np.uint8)
    got = np.asarray(Image.open(str(tmp_path / "peer.csv") + ".ppm"))
    assert (got == expected).all()
    r = json.loads((tmp_path / "run" / "summary.json").read_text())["ros2"]
    assert r["images_taken"] > 30 and r["images_dropped"] > 10, r  # every fourth was of the wrong size
    bad = subprocess.run([BINARY, "run", str(SCENE), "--set", "{ros2: false}", "--camera", "nose=ros2:/peer/image_raw", "--out", str(tmp_path / "bad")],
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "reads a ROS 2 topic, which needs the scene on ROS 2 (expected a ros2: section, or --ros2)" in bad.stderr, bad.stderr


def test_the_pursuit_brain_drives_a_robot_outside_the_simulation(tmp_path):
    # snake_pursuit_external.yaml: the brain and transfer functions of snake_pursuit.yaml, the
    # robot a peer process that turns its eyes as commanded and draws what its left eye sees
    d = domain()
    robot = subprocess.Popen([PEER, "snake", str(d), "45"])
    external = subprocess.run([BINARY, "run", str(REPO / "scenes" / "snake_pursuit_external.yaml"), "--realtime",
                               "--set", f"{{ros2: {{domain_id: {d}, rate_hz: 100, signals: [world.ball.pos.y]}}}}", "--out", str(tmp_path / "external")],
                              capture_output=True, text=True, timeout=120)
    robot.kill()
    robot.wait()
    assert external.returncode == 0, external.stderr
    simulated = subprocess.run([BINARY, "run", str(REPO / "scenes" / "snake_pursuit.yaml"), "--no-video", "--out", str(tmp_path / "simulated")],
                               capture_output=True, text=True, timeout=300)
    assert simulated.returncode == 0, simulated.stderr
    ext = json.loads((tmp_path / "external" / "summary.json").read_text())
    sim = json.loads((tmp_path / "simulated" / "summary.json").read_text())
    for f in ("0.1", "0.2", "0.3"):
        key = f"pursuit_{f}hz.gain"
        assert ext["metrics"][key] == pytest.approx(sim["metrics"][key], rel=0.10), (key, ext["metrics"], sim["metrics"])
        assert ext["metrics"][key] > 0.8
    r = ext["ros2"]
    # its eye's frames at about 60 a second and its joint states at 100, all taken
    assert r["images_taken"] > 0.8 * 60 * 36.6 and r["states_taken"] > 0.8 * 100 * 36.6 and r["images_dropped"] == r["states_dropped"] == 0, r
