"""Headless Chromium through Selenium, for the tests of the pages NeuroLoop writes and serves.

The flags keep Chromium off the network (this project's pages need none) and let it run as
root in CI; the browser's console is kept so that a test can require a page without errors.
"""
import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("NEUROLOOP_BINARY", str(REPO / "build" / "neuroloop"))


def chromium_options():
    from selenium.webdriver.chrome.options import Options

    o = Options()
    o.binary_location = "/usr/bin/chromium"
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--autoplay-policy=no-user-gesture-required",
                 "--window-size=1400,1000"):
        o.add_argument(flag)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return o


@pytest.fixture
def browser(tmp_path):
    webdriver = pytest.importorskip("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service

    opts = chromium_options()
    opts.add_argument(f"--user-data-dir={tmp_path / 'chromium-profile'}")
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    driver.set_page_load_timeout(30)
    try:
        yield driver
    finally:
        driver.quit()


def console_errors(driver):
    """The SEVERE entries of the browser console since the last call."""
    return [e for e in driver.get_log("browser") if e.get("level") == "SEVERE"]


def element_png(driver, css):
    """A screenshot of one element, decoded as an RGB NumPy array."""
    import io

    import numpy as np
    from PIL import Image
    from selenium.webdriver.common.by import By

    png = driver.find_element(By.CSS_SELECTOR, css).screenshot_as_png
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))
