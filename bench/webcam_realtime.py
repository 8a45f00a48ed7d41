#!/usr/bin/python3
"""Real time with a person at the page: vnr_dog paced and filmed, as a person runs it, with and
without the browser, measured side by side.

    bench/webcam_realtime.py [--duration-s 20] [--repeats 3] [--video FILE]

(a) Paced (--realtime, video on): plain, and served with headless Chromium watching the page and
    driving the nose camera from its fake camera (playing FILE, by default the bar video of
    tests/web/fake_camera.py). Reported: each run's lag distribution from summary.json (median,
    99th and 99.9th percentile, maximum, steps later than 5 and 20 ms). Target: in both, 99.9 % of
    steps within 5 ms and none later than 20 ms.
(b) As fast as possible (no --realtime): the same two; compared: run wall time, and the run's
    own CPU time (all its threads). Target: served with the page watching and driving ≤ 1.10 ×
    plain in wall time. On two cores the browser's own work (drawing the page, encoding the
    webcam's JPEGs) shares them with the run, and shows in its wall time, not its CPU time.

Repeats are interleaved, so that background load hits each variant alike; medians are reported.
Exits 1 if a target is missed. Run it alone on the machine: it measures the machine's two cores.
"""
import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "web"))
import fake_camera  # noqa: E402
from live_run import LiveRun  # noqa: E402
from webcam_page import acting_browser, start_acting  # noqa: E402


def one(tmp, duration, paced, browser, video):
    out = Path(tmp) / f"{'browser' if browser else 'plain'}-{time.monotonic_ns()}"
    args = ["--duration-s", str(duration)] + (["--realtime"] if paced else [])
    driver = None
    if browser:
        driver = acting_browser(video, Path(tmp) / f"profile-{time.monotonic_ns()}")
        driver.get("about:blank")  # the browser started, as a person's is before they open the page
    try:
        run = LiveRun("vnr_dog.yaml", out, *args, *(["--camera", "nose=browser"] if browser else []), serve="127.0.0.1:0" if browser else None)
        if driver:
            start_acting(driver, run)
        code, _, err = run.wait(timeout=900)
    finally:
        if driver:
            driver.quit()
    if code != 0:
        sys.exit(f"vnr_dog exited {code}: {err}")
    return json.loads((out / "summary.json").read_text())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration-s", type=float, default=20)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--video", help="what the fake camera plays (Y4M or MJPEG); default: the bar video")
    a = ap.parse_args()
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        video = a.video
        if not video:
            video = str(Path(tmp) / "bars.y4m")
            fake_camera.write_y4m(video, [("still", 2), ("vertical", 3), ("horizontal", 3), ("still", 4)])
        for paced in (True, False):
            for k in range(a.repeats):
                for browser in ((False, True) if k % 2 == 0 else (True, False)):
                    rows.setdefault((paced, browser), []).append(one(tmp, a.duration_s, paced, browser, video))
    ok = True
    print(f"vnr_dog, {a.duration_s} s simulated, video on; {a.repeats} runs each, interleaved")
    print("(a) paced: lag behind the wall clock [ms] per run")
    print(f"  {'':10}{'median':>8}{'p99':>8}{'p99.9':>8}{'max':>8}{'>5 ms':>8}{'>20 ms':>8}")
    for browser in (False, True):
        for s in rows[(True, browser)]:
            q = s["realtime_lag_ms"]
            print(f"  {'browser' if browser else 'plain':10}{q['median']:8.2f}{q['p99']:8.2f}{q['p99_9']:8.2f}{q['max']:8.2f}{q['over_5ms']:8d}{q['over_20ms']:8d}")
            ok &= q["p99_9"] <= 5 and q["over_20ms"] == 0
    walls = {b: statistics.median(s["run_wall_s"] for s in rows[(False, b)]) for b in (False, True)}
    cpus = {b: statistics.median(s["run_cpu_s"] for s in rows[(False, b)]) for b in (False, True)}
    ratio = walls[True] / walls[False]
    print(f"(b) as fast as possible: run wall time plain {walls[False]:.2f} s, served with the page watching and driving {walls[True]:.2f} s: "
          f"{ratio:.3f} x (target ≤ 1.10); the run's CPU time {cpus[False]:.2f} s and {cpus[True]:.2f} s: {cpus[True] / cpus[False]:.3f} x")
    frames = [s["live"]["browser_cameras"]["nose"] for s in rows[(True, True)]]
    print(f"browser frames per paced run: accepted {[f['accepted'] for f in frames]}, dropped {[sum(f['dropped'].values()) for f in frames]}")
    ok &= ratio <= 1.10
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
