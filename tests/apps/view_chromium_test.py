"""`rrrt view` in headless Chromium (Debian's chromium), network off: the
page loads from the file alone, the robot is drawn, and moving the slider
moves it: two screenshots differ where the robot is (its projected bounds
before and after, as the page reports them) and nowhere else in the 3D view
(the camera is a function of the scene, so the rest is the same). The
page's bench mode reports a frame rate.

usage: view_chromium_test.py RRRT SCENES_DIR WORK_DIR
Exit 77 (skipped) without chromium, unless CI=true.
"""
import os
import re
import shutil
import subprocess
import sys

import matplotlib.image
import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "papers"))
import headless_chromium  # noqa: E402

WIDTH, HEIGHT, BAR = 800, 600, 40  # the page's control bar is BAR pixels high at the bottom


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def main():
    rrrt, scenes, work = sys.argv[1:4]
    if not headless_chromium.chromium_program():
        print("view_chromium_test: no chromium (Debian package chromium)")
        sys.exit(1 if os.environ.get("CI") == "true" else 77)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cfg = os.path.join(scenes, "notch", "notch.cfg")
    path = os.path.join(scenes, "notch", "notch-witness.path")
    page = os.path.join(work, "notch.html")
    run = subprocess.run([rrrt, "view", cfg, "--path", path, "--out", page], capture_output=True, text=True)
    if run.returncode != 0:
        fail("rrrt view: " + run.stderr)
    print(run.stdout.strip())
    html = open(page, encoding="utf-8").read()
    # Self-contained: no script, style or image fetched from anywhere.
    if re.search(r"<(script|link|img)[^>]*\b(src|href)\s*=", html):
        fail("the page loads a file")
    if "REVISION=\"111\"" not in html:
        fail("three.js r111 is not inlined")

    with headless_chromium.Browser(WIDTH, HEIGHT) as browser:
        browser.open("file://" + page + "#t=0.2")
        browser.wait_for("window.rrrtViewer && window.rrrtViewer.ready")
        before_box = browser.evaluate("window.rrrtViewer.robotScreenBox()")
        browser.screenshot(os.path.join(work, "before.png"))
        # Move the slider as a user does: its value, then its input event.
        browser.evaluate("(() => { const s = document.getElementById('slider'); s.value = 700;"
                         " s.dispatchEvent(new Event('input')); return true; })()")
        after_box = browser.evaluate("window.rrrtViewer.robotScreenBox()")
        browser.screenshot(os.path.join(work, "after.png"))
        browser.open("file://" + page + "?bench=2")
        bench = browser.wait_for("window.rrrtBench", 60)
    print("robot before", before_box, "after", after_box, "bench", bench)

    before = matplotlib.image.imread(os.path.join(work, "before.png"))[: HEIGHT - BAR, :, :3]
    after = matplotlib.image.imread(os.path.join(work, "after.png"))[: HEIGHT - BAR, :, :3]
    if before.shape != (HEIGHT - BAR, WIDTH, 3):
        fail("screenshot of %s, expected %dx%d" % (before.shape, WIDTH, HEIGHT))
    changed = np.abs(before - after).max(axis=2) > 0.04
    robot = np.zeros_like(changed)
    for box in (before_box, after_box):
        x0, y0, x1, y1 = (int(np.floor(box[0])) - 3, int(np.floor(box[1])) - 3, int(np.ceil(box[2])) + 3,
                          int(np.ceil(box[3])) + 3)
        robot[max(0, y0):max(0, y1), max(0, x0):max(0, x1)] = True
    inside, outside = int((changed & robot).sum()), int((changed & ~robot).sum())
    print("changed pixels: %d where the robot is, %d elsewhere" % (inside, outside))
    if inside < 200:
        fail("the robot did not move on screen")
    if outside > 0:
        fail("%d pixels changed away from the robot" % outside)
    if abs(before_box[0] - after_box[0]) + abs(before_box[1] - after_box[1]) < 5:
        fail("the robot's projected box did not move")

    # The robot is drawn in its colour (sky blue, 0.34 0.71 0.91 lit) inside its box.
    x0, y0, x1, y1 = (int(v) for v in after_box)
    region = after[max(0, y0):y1 + 1, max(0, x0):x1 + 1]
    blue = (region[:, :, 2] > region[:, :, 0] + 0.2) & (region[:, :, 2] > 0.5)
    if blue.sum() < 50:
        fail("no robot-coloured pixels where the robot is")
    if not (bench and bench["frames"] > 0 and bench["fps"] > 0):
        fail("bench mode reported %r" % bench)
    print("PASS")


if __name__ == "__main__":
    main()
