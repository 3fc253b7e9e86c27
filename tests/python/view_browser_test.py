"""tactus-view in headless Chromium (Debian's chromium and chromedriver, software WebGL):
the page draws the bench, and the hand moves while a scenario runs.

  python view_browser_test.py URL OUT_DIR SCENARIO_COMMAND...

Waits until at least 5 % of the canvas differs from its background (the bench is drawn),
starts the scenario (a `tactus scenario ... --live`, slowed), takes two screenshots a
second apart while it moves the arms and checks that the pixels over the hand differ between
them (it moved). The screenshots are left in OUT_DIR.
"""
import pathlib
import subprocess
import sys
import time
import unittest

import numpy as np
from PIL import Image
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

URL, OUT, SCENARIO = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3:]


def browser():
    o = webdriver.ChromeOptions()
    o.binary_location = "/usr/bin/chromium"
    for arg in ("--headless=new", "--no-sandbox", "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run",
                "--disable-quic", "--window-size=960,600"):
        o.add_argument(arg)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)


def canvas_pixels(driver, path):
    canvas = driver.find_element(By.TAG_NAME, "canvas")
    canvas.screenshot(str(path))
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


def drawn_fraction(img):
    # The background is the most common colour; count what differs from it.
    flat = img.reshape(-1, 3)
    colours, counts = np.unique(flat, axis=0, return_counts=True)
    background = colours[np.argmax(counts)]
    return float(np.mean(np.abs(flat - background).sum(axis=1) > 30))


class ViewInTheBrowser(unittest.TestCase):
    def test_the_bench_is_drawn_and_the_hand_moves(self):
        OUT.mkdir(parents=True, exist_ok=True)
        d = browser()
        try:
            d.get(URL)
            fraction, deadline = 0.0, time.monotonic() + 90
            while time.monotonic() < deadline:
                try:
                    fraction = drawn_fraction(canvas_pixels(d, OUT / "wait.png"))
                except Exception:  # no canvas yet
                    fraction = 0.0
                if fraction >= 0.05:
                    break
                time.sleep(1.0)
            self.assertGreaterEqual(fraction, 0.05, "the bench was not drawn within 90 s")
            # Both screenshots while the scenario's acquire moves the arms: its approach starts
            # 1.3 s of sim time in, then the fingers close and lift the ball until about 5.3 s.
            # The caller runs it slowed (--live-rate 0.2: 26 s of wall time in motion), as a
            # software-rendered screenshot on a loaded machine takes seconds itself.
            run = subprocess.Popen(SCENARIO, stdout=subprocess.DEVNULL)
            try:
                start = time.monotonic()
                time.sleep(7.0)  # 1.4 s of sim time: the approach is under way
                changed, a = 0.0, None
                # Pairs a second apart until the hand has moved between the two, while the
                # scenario runs (a screenshot on a loaded machine can take seconds).
                while run.poll() is None:
                    a = canvas_pixels(d, OUT / "view_1.png")
                    taken_a = time.monotonic() - start
                    time.sleep(1.0)
                    b = canvas_pixels(d, OUT / "view_2.png")
                    changed = moved(a, b)
                    print(f"screenshots {taken_a:.1f} s and {time.monotonic() - start:.1f} s "
                          f"into the run: {100 * changed:.2f} % of the pixels over the hand "
                          "changed", flush=True)
                    if changed > 0.002:
                        break
            finally:
                if run.poll() is None:
                    run.terminate()
                    run.wait(timeout=30)
        finally:
            d.quit()
        self.assertIsNotNone(a, "the scenario ended before the first screenshot")
        self.assertGreaterEqual(drawn_fraction(a), 0.05)
        print(f"drawn {100 * drawn_fraction(a):.1f} % of the canvas")
        self.assertGreater(changed, 0.002, "the hand did not move between two screenshots "
                                           "a second apart while the scenario ran")


def moved(a, b):
    """The fraction of the pixels over the hand (the middle of the canvas, where the camera
    looks) that differ between two screenshots."""
    h, w = a.shape[:2]
    hand = (slice(h // 4, 3 * h // 4), slice(w // 4, 3 * w // 4))
    return float(np.mean(np.abs(a[hand] - b[hand]).sum(axis=2) > 30))


if __name__ == "__main__":
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(ViewInTheBrowser)
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
