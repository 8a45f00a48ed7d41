#!/usr/bin/python3
"""What serving the live page costs a trial, measured side by side.

    bench/live_overhead.py [--scene vnr_dog.yaml] [--duration-s 8] [--repeats 3] [--reader] [-- RUN ARGS]

(a) As fast as possible: the scene without --serve, and with --serve and a client that keeps
    asking for the camera and never reads an answer (a stalled or vanished browser: its socket
    fills, the server's thread for it blocks until its write timeout, the client asks again).
    Compared: summary.json's real_time_factor. Target: served / plain ≥ 0.95. With --reader, a
    second client polls as the page does (state and the newest pane, 20 times a second), so the
    loop publishes all along (the stalled one alone lets the view lapse while its thread blocks).
(b) Under --realtime, the same two: summary.json's deadline_misses and max_lag_ms.

Repeats are interleaved, so that background load hits each variant alike; medians are reported.
Exits 1 if (a)'s target is missed. Run it alone on the machine.
"""
import argparse
import json
import socket
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "web"))
from live_run import LiveRun  # noqa: E402


def stalled_client(run, stop):
    """Sends requests for pane 0 on one connection, ten a second, and never reads."""
    host, port = run.url.split("//")[1].split(":")
    request = f"GET /api/pane/0.jpg?client=stalled HTTP/1.1\r\nHost: {host}:{port}\r\nX-NeuroLoop-Token: {run.token}\r\n\r\n".encode()
    while not stop.is_set():
        try:
            s = socket.create_connection((host, int(port)), timeout=1)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            while not stop.is_set():
                s.sendall(request)
                time.sleep(0.1)
        except OSError:
            time.sleep(0.1)  # the server gave up on it: come back, as a stuck page would


def reader(run, stop):
    """Polls as the page does: the state, and pane 0 when it has a newer frame."""
    seen = 0
    while not stop.is_set():
        try:
            s = run.state("reader")
            if s["frame_seq"] and s["frame_seq"][0] > seen:
                seen = s["frame_seq"][0]
                run.get("/api/pane/0.jpg", "reader")
        except OSError:
            pass
        time.sleep(0.05)


def one(scene, duration, realtime, served, tmp, extra, with_reader):
    out = Path(tmp) / f"{'served' if served else 'plain'}-{time.monotonic_ns()}"
    args = ["--duration-s", str(duration), "--threads", "1", *extra] + (["--realtime"] if realtime else [])
    run = LiveRun(scene, out, *args, serve="127.0.0.1:0" if served else None)
    stop = threading.Event()
    if served:
        threading.Thread(target=stalled_client, args=(run, stop), daemon=True).start()
        if with_reader:
            threading.Thread(target=reader, args=(run, stop), daemon=True).start()
    code, _, err = run.wait(timeout=600)
    stop.set()
    if code != 0:
        sys.exit(f"{scene} exited {code}: {err}")
    s = json.loads((out / "summary.json").read_text())
    return s["real_time_factor"], s["deadline_misses"], s["max_lag_ms"], (s.get("live") or {})


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="vnr_dog.yaml")
    ap.add_argument("--duration-s", type=float, default=8)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--reader", action="store_true", help="also a client that reads, as the page does")
    ap.add_argument("extra", nargs="*", help="more arguments for neuroloop run (after --), e.g. --no-video")
    a = ap.parse_args()
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for realtime in (False, True):
            for k in range(a.repeats):
                for served in ((False, True) if k % 2 == 0 else (True, False)):
                    rows.setdefault((realtime, served), []).append(one(a.scene, a.duration_s, realtime, served, tmp, a.extra, a.reader))
    med = lambda realtime, served, i: statistics.median(r[i] for r in rows[(realtime, served)])  # noqa: E731
    print(f"{a.scene} {' '.join(a.extra)}, {a.duration_s} s simulated, medians of {a.repeats}, served with a stalled client{' and a reader' if a.reader else ''}")
    print(f"{'':28}{'plain':>12}{'served':>12}")
    print(f"{'real-time factor':28}{med(False, False, 0):12.3f}{med(False, True, 0):12.3f}")
    print(f"{'--realtime deadline misses':28}{med(True, False, 1):12.0f}{med(True, True, 1):12.0f}")
    print(f"{'--realtime max lag [ms]':28}{med(True, False, 2):12.1f}{med(True, True, 2):12.1f}")
    for realtime in (False, True):
        for served in (False, True):
            print(f"  {'--realtime ' if realtime else ''}{'served' if served else 'plain'}: real-time factors "
                  f"{[round(r[0], 3) for r in rows[(realtime, served)]]}, deadline misses {[r[1] for r in rows[(realtime, served)]]}")
    live = [r[3] for r in rows[(False, True)]]
    print(f"served runs published {[x.get('published') for x in live]} snapshots, dropped {[x.get('dropped_snapshots') for x in live]}")
    ratio = med(False, True, 0) / med(False, False, 0)
    print(f"served / plain real-time factor: {ratio:.3f} (target ≥ 0.95)")
    return 0 if ratio >= 0.95 else 1


if __name__ == "__main__":
    sys.exit(main())
