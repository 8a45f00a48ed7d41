"""`neuroloop run --serve`: the live page in headless Chromium, its routes, its controls, and
that watching a trial does not change what it computes."""
import http.client
import json
import os
import socket
import subprocess
import time

import numpy as np
import pytest
from selenium.webdriver.common.by import By

from conftest import BINARY, REPO, console_errors, element_png
from live_run import LiveRun, http_status, until

SHOTS = "/tmp/shots"


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    # vnr_dog films its observer and the nose camera; --realtime keeps it on screen long enough
    run = LiveRun("vnr_dog.yaml", tmp_path_factory.mktemp("live") / "run", "--duration-s", "60", "--realtime", "--threads", "1")
    yield run
    run.close()


def sim_time(driver):
    el = driver.find_element(By.ID, "sim-time")
    return float(el.get_attribute("data-t")), int(el.get_attribute("data-steps"))


def status(driver):
    return driver.find_element(By.ID, "status").text


def differs(a, b):
    return a.shape != b.shape or np.abs(a.astype(int) - b.astype(int)).max() > 30


def test_page_shows_the_trial_and_drives_it(served, browser):
    browser.set_window_size(1400, 1300)  # the whole page in its screenshots
    browser.get(served.page)
    until(lambda: sim_time(browser)[0] > 1.0)
    until(lambda: browser.find_elements(By.CSS_SELECTOR, "#events tbody tr"))
    os.makedirs(SHOTS, exist_ok=True)
    browser.save_screenshot(f"{SHOTS}/live_running.png")
    views = [element_png(browser, "#pane-0"), element_png(browser, "#pane-1")]
    raster = element_png(browser, "#raster")
    time.sleep(1.0)
    assert differs(views[0], element_png(browser, "#pane-0")) or differs(views[1], element_png(browser, "#pane-1")), "the camera panes did not change in a second"
    assert differs(raster, element_png(browser, "#raster")), "the raster did not change in a second"
    # the picker starts with a few signals plotted and the events table has the start row
    assert browser.find_elements(By.CSS_SELECTOR, "#signal-picker option:checked")
    assert "start" in browser.find_element(By.ID, "events").text

    browser.find_element(By.ID, "pause").click()
    until(lambda: status(browser) == "paused")
    held, steps = sim_time(browser)
    time.sleep(0.8)
    assert sim_time(browser) == (held, steps), "simulated time moved while paused"
    browser.save_screenshot(f"{SHOTS}/live_paused.png")

    browser.find_element(By.ID, "step").click()
    until(lambda: sim_time(browser)[1] != steps)
    time.sleep(0.5)
    t1, s1 = sim_time(browser)
    assert s1 == steps + 1 and t1 == pytest.approx(held + 0.001), "single step did not advance by one 1 ms step"

    browser.find_element(By.ID, "resume").click()
    until(lambda: sim_time(browser)[0] > t1 + 0.3)
    assert status(browser) == "running"
    assert console_errors(browser) == []


def test_other_paths_are_404(served):
    for path in ("/etc/passwd", "/../CMakeLists.txt", "/index.html", "/live.js.map", "/api/nothing", "/api/pane/99.jpg?client=t", "/src/loop/live/page/live.js"):
        conn = http.client.HTTPConnection("127.0.0.1", served.port, timeout=10)
        conn.request("GET", path, headers={"X-NeuroLoop-Token": served.token})
        assert conn.getresponse().status == 404, path
        conn.close()
    assert http_status(served.url + "/live.js") == 200
    # a control is a POST: reading its address changes nothing
    assert http_status(served.url + "/api/stop?client=t", served.token) == 404


def test_the_scene_sounds_are_served_from_memory(served):
    info = json.loads(served.get("/api/info"))
    keys = [x["key"] for x in info["sounds"]]
    assert "bark" in keys and "growl" in keys, keys
    wav = served.get(f"/api/sound/{keys.index('bark')}.wav")
    assert wav[:4] == b"RIFF" and wav[8:16] == b"WAVEfmt " and int.from_bytes(wav[24:28], "little") == 22050
    assert http_status(f"{served.url}/api/sound/{len(keys)}.wav?client=test", served.token) == 404


def test_at_most_eight_clients(served):
    codes = [http_status(f"{served.url}/api/info?client=extra{i}", served.token) for i in range(12)]
    # the clients of the tests before may still count for a few seconds
    n_ok = codes.count(200)
    assert 4 <= n_ok <= 8 and codes == [200] * n_ok + [503] * (12 - n_ok), codes
    assert json.loads(served.get("/api/state", "extra0"))["clients"] == 8
    assert http_status(served.url + "/api/info", served.token) == 503, "a request without a client id"


def listening_addresses(port):
    found = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with open(table) as f:
            for line in f.readlines()[1:]:
                local, state = line.split()[1], line.split()[3]
                addr, p = local.split(":")
                if int(p, 16) == port and state == "0A":
                    found.append(addr)
    return found


def test_listens_on_loopback_only(served):
    port = served.port
    assert listening_addresses(port) == ["0100007F"]  # 127.0.0.1, little-endian hex
    ips = [ip for ip in subprocess.run(["hostname", "-I"], capture_output=True, text=True).stdout.split() if ":" not in ip and not ip.startswith("127.")]
    if not ips:
        pytest.skip("no non-loopback address to try")
    with pytest.raises(OSError):
        socket.create_connection((ips[0], port), timeout=2).close()


def test_stop_ends_the_run_with_complete_outputs(served):
    client = "extra0"  # admitted by the test before, when the page was full
    assert not served.state(client)["over"]
    served.post("stop", client)
    code, out, err = served.wait()
    assert code == 0, err
    summary = json.loads((served.out / "summary.json").read_text())
    assert summary["status"] == "stopped" and summary["stopped"] and not summary["interrupted"]
    assert 0 < summary["simulated_s"] < 60
    assert summary["live"]["published"] > 0 and summary["live"]["max_clients"] >= 1
    events = (served.out / "events.csv").read_text().splitlines()
    assert [e for e in events if ",loop,stopped," in e] and events[-1].split(",")[2] == "end"
    assert (served.out / "spikes.csv").exists() and not (served.out / "spikes.csv.part").exists()


def test_watching_and_pausing_change_nothing(tmp_path):
    args = ("--duration-s", "2", "--no-video", "--seed", "11")
    plain = LiveRun("vnr_dog.yaml", tmp_path / "plain", *args, serve=None)
    assert plain.wait()[0] == 0
    run = LiveRun("vnr_dog.yaml", tmp_path / "served", *args)
    try:
        # a client that watches all along and holds the loop a few times, single-stepping once
        for _ in range(3):
            run.state()
            run.post("pause")
            until(lambda: run.state()["paused"])
            run.post("step")
            time.sleep(0.1)
            run.post("resume")
            time.sleep(0.15)
        while run.proc.poll() is None:
            try:
                run.state()
            except OSError:
                break
            time.sleep(0.05)
        assert run.wait()[0] == 0
    finally:
        run.close()
    for name in ("spikes.csv", "events.csv"):
        assert (tmp_path / "served" / name).read_bytes() == (tmp_path / "plain" / name).read_bytes(), name
    summary = json.loads((tmp_path / "served" / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["live"]["paused_s"] > 0


def test_listens_where_a_host_is_named_only_when_meant(tmp_path):
    refused = subprocess.run([BINARY, "run", str(REPO / "scenes" / "closed_loop_demo.yaml"), "--out", str(tmp_path / "refused"), "--serve", "0.0.0.0:0"],
                             capture_output=True, text=True, timeout=60)
    assert refused.returncode == 2 and "--serve: '0.0.0.0:0' would open the trial's controls and cameras to other machines" in refused.stderr, refused.stderr
    assert not (tmp_path / "refused").exists()
    run = LiveRun("closed_loop_demo.yaml", tmp_path / "run", "--realtime", "--duration-s", "20", "--serve-remote", serve="0.0.0.0:0")
    try:
        assert listening_addresses(run.port) == ["00000000"]
        assert run.url.startswith("http://127.0.0.1:"), "the address printed is one this machine's browser opens"
        assert json.loads(run.get("/api/info"))["name"] == "closed_loop_demo"
        run.proc.kill()
        assert "warning: serving on 0.0.0.0" in run.proc.communicate()[1]
    finally:
        run.close()


def test_a_bad_address_is_bad_input(tmp_path):
    for bad in ("localhost:99999", "8080x", ":"):
        r = subprocess.run([BINARY, "run", str(REPO / "scenes" / "closed_loop_demo.yaml"), "--out", str(tmp_path / "run"), "--serve", bad],
                           capture_output=True, text=True, timeout=60)
        assert r.returncode == 2 and f"--serve: '{bad}' is not an address to serve on (expected [HOST:]PORT" in r.stderr, r.stderr
        assert not (tmp_path / "run").exists()
