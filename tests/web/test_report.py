"""report.html opened from disk in headless Chromium: no network, no console errors, the
embedded video plays, the figure and raster load, the summary table holds summary.json's
values, and markup an actor says stays text."""
import json
import os
import subprocess
import time

import numpy as np
import pytest
from selenium.webdriver.common.by import By

from conftest import BINARY, REPO, console_errors, element_png

SHOTS = "/tmp/shots"
HOSTILE = "<script>document.title='pwned'</script><img src=x onerror=\"document.title='pwned'\">"


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    """vnr_dog for 2 s (video, figure, raster), with an actor line that is markup."""
    tmp = tmp_path_factory.mktemp("report")
    scene = (REPO / "scenes" / "vnr_dog.yaml").read_text()
    scene = scene.replace("../", f"{REPO}/").replace("file: assets/", f"file: {REPO}/scenes/assets/")
    walk = "- {at_s: 0.5, do: walk_to, x_m: 1.8, y_m: 0}"
    assert walk in scene
    scene = scene.replace(walk, "- {at_s: 0.2, do: say, text: " + json.dumps(HOSTILE) + "}\n        " + walk)
    (tmp / "vnr_dog.yaml").write_text(scene)
    out = tmp / "run"
    r = subprocess.run([BINARY, "run", str(tmp / "vnr_dog.yaml"), "--duration-s", "2", "--out", str(out)], cwd=REPO,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture
def report(browser, run_dir):
    browser.get((run_dir / "report.html").as_uri())
    return browser


def test_opens_from_disk_and_shows_the_run(report, run_dir):
    """One page load for the checks of what is on it: each browser start costs seconds here."""
    assert report.current_url.startswith("file://")
    assert console_errors(report) == []
    # everything is inline: nothing is fetched from outside the file
    sources = report.execute_script(
        "return [...document.querySelectorAll('[src],[href]')].map(e => e.getAttribute('src') || e.getAttribute('href'))")
    assert sources
    for s in sources:
        assert s.startswith(("data:", "#")) or "://" not in s, s
    assert report.execute_script("return performance.getEntriesByType('resource').filter(r => !r.name.startsWith('data:')).length") == 0

    # the figure and the raster are loaded, and the raster is the run's own
    for image in ("figure", "raster"):
        el = report.find_element(By.ID, image)
        assert report.execute_script("return arguments[0].complete && arguments[0].naturalWidth", el) > 0, image
    from PIL import Image
    with Image.open(run_dir / "raster.png") as png:
        size = list(png.size)
    assert report.execute_script("return [arguments[0].naturalWidth, arguments[0].naturalHeight]", report.find_element(By.ID, "raster")) == size

    # the summary table: summary.json's real-time factor, the metrics first
    summary = json.loads((run_dir / "summary.json").read_text())
    rows = report.execute_script(
        "return [...document.querySelectorAll('#summary-table tr')].map(r => [r.cells[0].textContent, r.cells[1].textContent, r.cells[1].title])")
    table = {key: (text, title) for key, text, title in rows}
    text, title = table["real_time_factor"]
    assert float(title) == summary["real_time_factor"]
    assert float(text) == pytest.approx(summary["real_time_factor"], rel=1e-3)
    assert table["steps"][0] == str(summary["steps"])
    assert table["status"][0] == "completed"
    keys = [key for key, _, _ in rows]
    assert keys[0].startswith("metrics.")
    assert {k for k in keys if k.startswith("metrics.")} == {"metrics." + k for k in summary["metrics"]}

    # the actor's markup is text in the events table and the timeline's tooltips, and never ran
    assert report.title == "vnr_dog — NeuroLoop run"
    assert report.execute_script("return document.scripts.length") == 0
    details = report.execute_script("return [...document.querySelectorAll('#events-table tbody tr')].map(r => r.cells[3].textContent)")
    assert HOSTILE in details
    tips = report.execute_script("return [...document.querySelectorAll('#timeline .mark title')].map(t => t.textContent)")
    assert any(t.endswith("say: " + HOSTILE) for t in tips)
    assert len(tips) == len(details)  # a mark per event

    os.makedirs(SHOTS, exist_ok=True)
    height = report.execute_script("return document.documentElement.scrollHeight")
    report.set_window_size(1400, min(height + 100, 8000))
    report.save_screenshot(os.path.join(SHOTS, "report.png"))
    assert console_errors(report) == []


def test_the_video_plays(report):
    video = report.find_element(By.ID, "run-video")
    assert video.get_attribute("src").startswith("data:video/mp4;base64,")
    assert report.execute_script("return arguments[0].autoplay && arguments[0].loop && arguments[0].muted", video)
    assert report.execute_script("return arguments[0].duration", video) > 1.5

    def now():
        return report.execute_script("return arguments[0].currentTime", video)

    def until(condition, timeout=8):
        deadline = time.monotonic() + timeout
        while not condition() and time.monotonic() < deadline:
            time.sleep(0.02)

    # from the start and once through, so the clock cannot wrap round the 2 s loop
    report.execute_script("arguments[0].scrollIntoView(); arguments[0].loop = false; arguments[0].currentTime = 0; arguments[0].play()", video)
    until(lambda: now() > 0.02)
    t0 = now()
    a = element_png(report, "#run-video")
    # a second of the video's own clock: a loaded machine may stall the decoder, not the test
    until(lambda: now() >= t0 + 1.0 or report.execute_script("return arguments[0].ended", video))
    t1 = now()
    b = element_png(report, "#run-video")
    assert report.execute_script("return arguments[0].error", video) is None
    assert t1 >= t0 + 1.0, (t0, t1)
    assert a.shape == b.shape and np.abs(a.astype(int) - b.astype(int)).max() > 30
    assert console_errors(report) == []
