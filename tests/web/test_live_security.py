"""The live page's server as an attacker on this machine would try it: without the token, from
another site's page, under another host name, on a port taken by another run, with slow
connections, and with frames that are too large or not frames at all. Every refusal must leave the
trial running, and summary.json must count what was refused."""
import http.client
import io
import json
import random
import socket
import subprocess
import threading
import time
import urllib.error

import numpy as np
import pytest
from PIL import Image

from conftest import BINARY, REPO
from live_run import LiveRun, until

API_GETS = ("/api/info", "/api/state", "/api/pane/0.jpg", "/api/sound/0.wav")
ACCEPTED = []  # frames the tests before the fuzzing had taken: summary.json counts the whole run's
API_POSTS = ("/api/pause", "/api/resume", "/api/step", "/api/realtime?on=1", "/api/stop", "/api/camera/nose")


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    run = LiveRun("vnr_dog.yaml", tmp_path_factory.mktemp("secure") / "run", "--duration-s", "300", "--realtime", "--no-video",
                  "--threads", "1", "--camera", "nose=browser")
    yield run
    run.close()


def status_of(run, method, path, headers=None, body=None):
    conn = http.client.HTTPConnection("127.0.0.1", run.port, timeout=10)
    try:
        conn.request(method, path, body=body, headers=headers or {})
        return conn.getresponse().status
    finally:
        conn.close()


def sim_time(run):
    return run.state()["t_s"]


def goes_on(run):
    t0 = sim_time(run)
    until(lambda: sim_time(run) > t0 + 0.2, timeout=10)
    assert not run.state()["over"]


def jpeg(array):
    out = io.BytesIO()
    Image.fromarray(array).save(out, "JPEG", quality=85)
    return out.getvalue()


def test_no_token_is_403_on_every_api_route(served):
    for path in API_GETS:
        assert status_of(served, "GET", f"{path}?client=x") == 403, path
    for path in API_POSTS:
        assert status_of(served, "POST", f"{path}{'&' if '?' in path else '?'}client=x", body=b"") == 403, path
    wrong = {"X-NeuroLoop-Token": "0" * 32}
    assert status_of(served, "GET", "/api/info?client=x", wrong) == 403
    assert status_of(served, "GET", f"/api/info?client=x&token={served.token[:-1]}0") == 403
    # the page itself is open: it holds nothing, and asks for its token
    assert status_of(served, "GET", "/") == 200
    assert status_of(served, "GET", "/api/info?client=x", {"X-NeuroLoop-Token": served.token}) == 200
    goes_on(served)


def test_cross_site_posts_are_refused_and_the_trial_goes_on(served):
    for origin in ("http://evil.example", "null", f"http://127.0.0.1:{served.port + 1}"):
        headers = {"Origin": origin, "X-NeuroLoop-Token": served.token}
        assert status_of(served, "POST", "/api/stop?client=x", headers, b"") == 403, origin
        assert status_of(served, "POST", "/api/pause?client=x", headers, b"") == 403, origin
    # a form posts without the custom header: the cookie alone, from another site, is refused too
    cookie = {"Origin": "null", "Cookie": f"neuroloop_{served.port}={served.token}", "Content-Type": "application/x-www-form-urlencoded"}
    assert status_of(served, "POST", "/api/stop?client=x", cookie, b"a=1") == 403
    goes_on(served)
    assert not served.state()["paused"]


def test_a_foreign_host_header_is_refused(served):
    for host in (f"evil.example:{served.port}", "127.0.0.1", f"127.0.0.1:{served.port + 1}"):
        headers = {"Host": host, "X-NeuroLoop-Token": served.token}
        assert status_of(served, "GET", "/api/info?client=x", headers) == 403, host
        assert status_of(served, "POST", "/api/stop?client=x", headers, b"") == 403, host
        assert status_of(served, "GET", "/", headers) == 403, host
    goes_on(served)


def test_bodies_other_than_the_apis_plain_ones_are_refused_unread(served):
    # httplib would read (and inflate) these before finding no route: a chunked or compressed
    # body of any size, or a body on a path or method that takes none
    token = {"X-NeuroLoop-Token": served.token}
    assert status_of(served, "POST", "/x", body=b"a" * 1000) == 403
    assert status_of(served, "PUT", "/api/stop?client=x", token, b"") == 403
    assert status_of(served, "DELETE", "/api/stop?client=x", token) == 403
    assert status_of(served, "POST", "/api/camera/nose?client=x", {**token, "Content-Encoding": "gzip"}, b"\x1f\x8b" + b"\0" * 100) == 403
    conn = http.client.HTTPConnection("127.0.0.1", served.port, timeout=10)
    conn.putrequest("POST", "/api/camera/nose?client=x")
    conn.putheader("X-NeuroLoop-Token", served.token)
    conn.putheader("Transfer-Encoding", "chunked")
    conn.endheaders()
    conn.send(b"5\r\nhello\r\n")
    assert conn.getresponse().status == 403
    conn.close()
    goes_on(served)


def test_a_second_run_on_a_served_port_fails_to_start(served, tmp_path):
    r = subprocess.run([BINARY, "run", str(REPO / "scenes" / "closed_loop_demo.yaml"), "--out", str(tmp_path / "second"),
                        "--serve", f"127.0.0.1:{served.port}"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stderr
    assert f"--serve: cannot listen on 127.0.0.1:{served.port} (Address already in use)" in r.stderr, r.stderr
    goes_on(served)


def slow_client(port, stop, opened):
    """A slowloris connection: a request line, then a header line every 0.4 s, never the end."""
    try:
        s = socket.create_connection(("127.0.0.1", port), timeout=5)
        s.sendall(f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n".encode())
        opened.append(1)
        while not stop.is_set():
            s.sendall(b"X-a: b\r\n")
            time.sleep(0.4)
    except OSError:
        pass  # closed by the server: the attacker opens another
    if not stop.is_set():
        slow_client(port, stop, opened)


def test_slow_connections_do_not_lock_the_page_out(served):
    stop, opened = threading.Event(), []
    threads = [threading.Thread(target=slow_client, args=(served.port, stop, opened), daemon=True) for _ in range(30)]
    for t in threads:
        t.start()
    # and connections that send nothing at all: together more than the server keeps open
    idle = [socket.create_connection(("127.0.0.1", served.port), timeout=5) for _ in range(15)]
    try:
        until(lambda: len(opened) >= 30, timeout=10)
        time.sleep(3)  # past the request deadline: every slow connection has been cut and reopened
        for _ in range(3):
            t0 = time.monotonic()
            for path in ("/", "/live.js", "/webcam.js", "/live.css"):
                assert status_of(served, "GET", path) == 200, path
            served.get("/api/info", client="slowtest")
            served.state(client="slowtest")
            assert time.monotonic() - t0 < 1.0, "the page took more than 1 s to load"
            time.sleep(0.5)
    finally:
        stop.set()
        for t in threads:
            t.join(timeout=5)
        for c in idle:
            c.close()
    assert len(opened) > 30, "the server never cut a slow connection"
    goes_on(served)


def test_one_page_drives_a_camera_at_a_time(served):
    frame = np.zeros((160, 160, 3), np.uint8)
    frame[:, 20:40] = 200
    good = jpeg(frame)
    assert json.loads(served.post("camera/nose", "driver", good))["frame"] == "accepted"
    ACCEPTED.append(1)
    with pytest.raises(urllib.error.HTTPError) as refused:
        served.post("camera/nose", "watcher", good)
    assert refused.value.code == 409
    # a watcher still watches
    assert not served.state("watcher")["over"]
    # once the driver has sent nothing for 2 s, another page may take the camera over
    time.sleep(2.2)
    assert json.loads(served.post("camera/nose", "watcher", good))["frame"] == "accepted"
    ACCEPTED.append(1)
    time.sleep(2.2)


def test_a_browser_camera_needs_the_page(tmp_path):
    r = subprocess.run([BINARY, "run", str(REPO / "scenes" / "vnr_dog.yaml"), "--out", str(tmp_path / "r"), "--camera", "nose=browser"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "--camera: camera 'nose' takes its frames from a browser, which needs the live page (expected --serve" in r.stderr, r.stderr
    assert not (tmp_path / "r").exists()


def test_oversized_and_fuzzed_frames_are_dropped_and_counted(served):
    assert json.loads(served.get("/api/info"))["browser_cameras"] == [{"name": "nose", "width": 160, "height": 160, "rate_hz": 10.0}]
    frame = np.zeros((160, 160, 3), np.uint8)
    frame[:, 60:80] = 255
    good = jpeg(frame)
    assert json.loads(served.post("camera/nose?t=0.5", "fuzzer", good))["frame"] == "accepted"
    conn = http.client.HTTPConnection("127.0.0.1", served.port, timeout=20)
    conn.request("POST", "/api/camera/nose?client=fuzzer", body=b"\xff" * (20 << 20), headers={"X-NeuroLoop-Token": served.token})
    assert conn.getresponse().status == 413
    conn.close()
    goes_on(served)
    rng = random.Random(5)
    wrong_size = jpeg(np.zeros((120, 160, 3), np.uint8))
    kinds = {"truncated": 0, "wrong_size": 0, "random": 0, "flipped": 0}
    codes = []
    for i in range(1000):
        kind = list(kinds)[i % 4]
        if kind == "truncated":
            body = good[: rng.randrange(0, len(good) - 2)]
        elif kind == "wrong_size":
            body = wrong_size
        elif kind == "random":
            body = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 3000)))
        else:
            body = bytearray(good)
            for _ in range(40):
                body[rng.randrange(2, 620)] = rng.randrange(256)  # the headers and tables, where every byte matters
            body = bytes(body)
        kinds[kind] += 1
        try:
            served.post("camera/nose", "fuzzer", body)
            codes.append(200)
        except Exception as e:  # urllib raises for 4xx
            codes.append(getattr(e, "code", 0))
    assert set(codes) <= {200, 422}, set(codes)
    served.post("stop", "fuzzer")
    code, out, err = served.wait()
    assert code == 0, err
    summary = json.loads((served.out / "summary.json").read_text())
    nose = summary["live"]["browser_cameras"]["nose"]
    dropped = sum(nose["dropped"].values())
    assert nose["dropped"]["too_large"] == 1
    assert nose["dropped"]["wrong_size"] >= kinds["wrong_size"]
    # every fuzzed frame is either dropped and counted, or decoded whole at the camera's size
    assert dropped - 1 == codes.count(422) and nose["accepted"] == len(ACCEPTED) + 1 + codes.count(200), nose
    assert nose["refused_busy"] == 1
    assert codes.count(422) >= 900, nose
    assert summary["live"]["forbidden_requests"] > 20
    assert summary["live"]["connections_evicted"] > 0
    assert "Corrupt JPEG" not in err, "the decoder printed warnings"
