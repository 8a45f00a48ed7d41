"""A person acts for the dog through their browser's camera: headless Chromium's fake camera plays
a video the test makes (still, a vertical bar grating sweeping, a horizontal one, still again),
the live page sends it as the dog's nose camera, and the dog's answers in events.csv are measured
against the video's own timing: it sits within 300 ms of the vertical sweep's start, stands within
300 ms of the horizontal one's, and lies and growls once the picture keeps still. The page shows
each behaviour as it comes. The trial is paced, served and filmed, as a person would run it."""
import json
import os
import time

import pytest
from selenium.webdriver.common.by import By

import fake_camera
from live_run import LiveRun, until
from webcam_page import acting_browser, behaviours, events, start_acting, video_origin_ms

SHOTS = "/tmp/shots"
SEGMENTS = [("still", 2), ("vertical", 3), ("horizontal", 3), ("still", 4)]
ANSWER_MS = 300


def first_after(found, t0_ms, t1_ms, sequence):
    return next((t for t, s in found if t0_ms <= t < t1_ms and s == sequence), None)


@pytest.mark.parametrize("seed", [3, 8])
def test_the_dog_answers_the_person_at_the_page(tmp_path, seed):
    video = tmp_path / "actor.y4m"
    starts = fake_camera.write_y4m(video, SEGMENTS)
    end_s = sum(s for _, s in SEGMENTS)
    run = LiveRun("vnr_dog.yaml", tmp_path / "run", "--duration-s", "60", "--realtime", "--seed", str(seed), "--camera", "nose=browser")
    driver = acting_browser(video, tmp_path / "profile")
    shown = []
    try:
        start_acting(driver, run)
        t_first = time.monotonic()
        os.makedirs(SHOTS, exist_ok=True)
        # the page's behaviour badge, read as a person would watch it, until the video has played through
        while time.monotonic() - t_first < end_s + 0.3:
            b = driver.find_element(By.ID, "behaviour").get_attribute("data-sequence")
            if b and (not shown or shown[-1] != b):
                shown.append(b)
                driver.save_screenshot(f"{SHOTS}/webcam_seed{seed}_{len(shown)}_{b}.png")
            time.sleep(0.05)
        status = driver.find_element(By.ID, "webcam-status-nose").text
        run.post("stop")
        code, _, err = run.wait(timeout=120)
    finally:
        driver.quit()
        run.close()
    assert code == 0, err

    rows = events(run.out)
    origin = video_origin_ms(rows)
    found = behaviours(rows)
    vertical, horizontal, still = (origin + 1000 * starts[i] for i in (1, 2, 3))
    sit = first_after(found, vertical, horizontal, "sit_bark")
    stand = first_after(found, horizontal, still, "stand_wag_breathe")
    lie = first_after(found, still, origin + 1000 * end_s, "lie_growl")
    report = f"video origin {origin:.0f} ms; behaviours {found}"
    assert sit is not None and sit - vertical <= ANSWER_MS, report
    assert stand is not None and stand - horizontal <= ANSWER_MS, report
    assert lie is not None and lie - still <= 1500, report
    # and nothing else meanwhile: no standing while the bar sweeps vertically, no sitting during the horizontal one
    assert first_after(found, sit, horizontal, "stand_wag_breathe") is None, report
    assert first_after(found, stand, still, "sit_bark") is None, report
    for b in ("sit_bark", "stand_wag_breathe", "lie_growl"):
        assert b in shown, f"the page never showed {b}: {shown}"
    assert shown.index("sit_bark") < shown.index("stand_wag_breathe") < len(shown) - 1 - shown[::-1].index("lie_growl")

    summary = json.loads((run.out / "summary.json").read_text())
    nose = summary["live"]["browser_cameras"]["nose"]
    assert sum(nose["dropped"].values()) == 0 and nose["refused_busy"] == 0, nose
    # the page sends the camera's 10 frames a second, and each is read
    assert nose["accepted"] >= 9 * end_s and nose["read"] >= 0.95 * nose["accepted"], nose
    assert "frames sent" in status and ", 0 dropped" in status, status
    lag = summary["realtime_lag_ms"]
    assert lag["steps"] == summary["steps"] and lag["median"] <= lag["p99"] <= lag["p99_9"] <= lag["max"]
    assert summary["video"]["frames"] > 0
