"""A person acting for the dog through the live page: headless Chromium whose fake camera plays a
video file, on the page of a run served with `--camera NAME=browser`; and the run's own record of
when that video's frames began, to measure the dog's answers against the video's timing."""
import csv
import re

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

from conftest import chromium_options
from live_run import until

FIRST_FRAME = re.compile(r"the page stamped it ([0-9.]+) s(?:, and its camera took it ([0-9.]+) ms before)?")


def acting_browser(video, profile):
    """Chromium whose camera is `video` (Y4M or MJPEG), granted to every page without asking."""
    o = chromium_options()
    for flag in ("--use-fake-device-for-media-stream", f"--use-file-for-fake-video-capture={video}",
                 "--use-fake-ui-for-media-stream", f"--user-data-dir={profile}"):
        o.add_argument(flag)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
    driver.set_page_load_timeout(30)
    return driver


def start_acting(driver, run, camera="nose"):
    """Opens the run's page and presses its "use my camera" button; returns once frames are taken."""
    driver.get(run.page)
    until(lambda: driver.find_elements(By.ID, f"webcam-{camera}"))
    driver.find_element(By.ID, f"webcam-{camera}").click()
    until(lambda: int(driver.find_element(By.ID, f"webcam-status-{camera}").get_attribute("data-accepted") or 0) > 0)


def events(run_dir):
    with open(run_dir / "events.csv", newline="") as f:
        return [(float(r["t_ms"]), r["source"], r["event"], r["detail"]) for r in csv.DictReader(f)]


def video_origin_ms(rows, camera="nose"):
    """The trial time at which the page's video was at its time 0: the first frame read, less the
    time since its camera took it, less the video time the page stamped it with. Its camera's
    capture time is the earliest the run can know of, so latencies measured from here include
    everything the person waits through after the camera saw them."""
    for t, source, what, detail in rows:
        if source == f"camera {camera}" and what == "browser_frames":
            m = FIRST_FRAME.search(detail)
            return t - float(m.group(2) or 0) - 1000 * float(m.group(1))
    raise AssertionError("the run read no frame from the browser")


def behaviours(rows):
    """[(t_ms, sequence)] of the motion program's behaviours, in order."""
    return [(t, d) for t, s, what, d in rows if s.startswith("motor.") and what == "sequence"]
