"""Moving pictures from Python: rrrt.render(animate=...) writes the video
`rrrt render --animate` writes (the same frame poses, the frame count and
size ffprobe reads), and rrrt.view returns the page `rrrt view` writes,
displayable inline in Jupyter (an iframe whose srcdoc is the page)."""
import html
import os
import shutil
import subprocess
import tempfile
import unittest

import rrrt
from rrrt_test_support import NOTCH_CFG, run_rrrt

WITNESS = os.path.join(os.path.dirname(NOTCH_CFG), "notch-witness.path")


class Animate(unittest.TestCase):
    def test_the_video_and_its_poses_are_the_programs(self):
        p = rrrt.load_problem(NOTCH_CFG)
        with tempfile.TemporaryDirectory() as d:
            mine, cli = os.path.join(d, "py.mp4"), os.path.join(d, "cli.mp4")
            report = rrrt.render(p, path=WITNESS, animate=mine, fps=12, duration=1, size=(96, 64), supersample=1,
                                 orbit=30, poses_out=os.path.join(d, "py.path"))
            self.assertEqual((report["frames"], report["width"], report["height"], report["fps"]), (12, 96, 64, 12))
            self.assertEqual(report["out"], mine)
            self.assertGreater(report["draw_seconds"], 0)
            code, _, err = run_rrrt("render", NOTCH_CFG, "--path", WITNESS, "--animate", cli, "--fps", "12",
                                    "--duration", "1", "--size", "96x64", "--supersample", "1", "--orbit", "30",
                                    "--quiet", "--poses-out", os.path.join(d, "cli.path"))
            self.assertEqual(code, 0, err)
            with open(os.path.join(d, "py.path")) as a, open(os.path.join(d, "cli.path")) as b:
                self.assertEqual(a.read(), b.read())
            if shutil.which("ffprobe"):
                out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries",
                                      "stream=codec_name,width,nb_read_frames", "-of", "csv=p=0", mine],
                                     capture_output=True, text=True).stdout.strip()
                self.assertEqual(out, "h264,96,12")

    def test_bad_options_raise_input_error_naming_them(self):
        p = rrrt.load_problem(NOTCH_CFG)
        with tempfile.TemporaryDirectory() as d:
            for kwargs, message in [({"animate": os.path.join(d, "a.avi")}, "must name a .mp4"),
                                    ({"animate": os.path.join(d, "a.mp4"), "fps": 0}, "--fps"),
                                    ({"animate": os.path.join(d, "a.mp4"), "size": (33, 20)}, "even width"),
                                    ({"animate": os.path.join(d, "a.mp4"), "out": os.path.join(d, "a.png")},
                                     "out and animate")]:
                with self.assertRaisesRegex(rrrt.InputError, message):
                    rrrt.render(p, path=WITNESS, **kwargs)
            self.assertEqual(os.listdir(d), [])


class View(unittest.TestCase):
    def test_the_page_is_the_programs_and_shows_inline(self):
        p = rrrt.load_problem(NOTCH_CFG)
        with tempfile.TemporaryDirectory() as d:
            page = rrrt.view(p, path=WITNESS, out=os.path.join(d, "py.html"))
            code, _, err = run_rrrt("view", NOTCH_CFG, "--path", WITNESS, "--out", os.path.join(d, "cli.html"))
            self.assertEqual(code, 0, err)
            with open(os.path.join(d, "cli.html"), encoding="utf-8") as f:
                self.assertEqual(page.html, f.read())
            with open(os.path.join(d, "py.html"), encoding="utf-8") as f:
                self.assertEqual(page.html, f.read())
            page.save(os.path.join(d, "saved.html"))
            self.assertTrue(os.path.exists(os.path.join(d, "saved.html")))
        shown = page._repr_html_()
        self.assertTrue(shown.startswith('<iframe srcdoc="'), shown[:40])
        srcdoc = shown[len('<iframe srcdoc="'):shown.index('" style=')]
        self.assertNotIn('"', srcdoc)
        self.assertEqual(html.unescape(srcdoc), page.html)
        self.assertIn("three.js r111", page.html)

    def test_bad_options_raise(self):
        p = rrrt.load_problem(NOTCH_CFG)
        with self.assertRaisesRegex(rrrt.InputError, "up: 'w' is not an axis"):
            rrrt.view(p, up="w")
        with self.assertRaisesRegex(rrrt.InputError, "elevation"):
            rrrt.view(p, elevation=100)


if __name__ == "__main__":
    unittest.main()
