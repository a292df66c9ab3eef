#!/usr/bin/python3
"""Runs papers/validation.py on two generated problems with a few poses and
checks the shape of the page it writes: the header, a row per problem and
backend, the suite table and the figure.
usage: validation_smoke_test.py RRRT_EXE WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RRRT, WORK = sys.argv[1], sys.argv[2]


class ValidationSmoke(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(os.path.join(WORK, "docs"))
        cls.page = os.path.join(WORK, "docs", "validation-results.md")
        cls.proc = subprocess.run(
            [sys.executable, os.path.join(ROOT, "papers", "validation.py"), "--rrrt", RRRT, "--problems",
             "notch,torus", "--samples", "8", "--out", cls.page, "--work", os.path.join(WORK, "work")],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)

    def test_page_has_header_tables_and_figure(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        with open(self.page) as f:
            page = f.read()
        for key in ("revision", "date", "machine", "libraries", "command", "each problem", "problems"):
            self.assertRegex(page, rf"(?m)^- {key}: \S", key)
        self.assertRegex(page, r"(?m)^- libraries: .*Bullet \d")
        for problem in ("notch", "torus"):
            self.assertRegex(page, rf"(?m)^\| {problem} \| cgal \(exact\) \| reference \| reference \| 0 \| [0-9.]+ us \| 1\.00 \|$")
        # Two backends per problem, each with its uniform and near-contact counts of 8 poses.
        rows = re.findall(r"(?m)^\| \| (fcl|bullet) \| (\d+)/8 / \d+ / \d+ \| (\d+)/8 / \d+ / \d+ \| ", page)
        self.assertEqual([r[0] for r in rows], ["fcl", "bullet", "fcl", "bullet"], page)
        self.assertRegex(page, r"(?m)^60 cases: cgal agrees with the exact ground truth in 60, fcl in \d+, bullet in \d+")
        self.assertRegex(page, r"(?m)^\| `vertex_above_face_1e-20` \| tiny-gap \| free \| 1e-20 \| free \| \*\*collide\*\* \|$")
        self.assertIn("(validation/false-answers.png)", page)
        self.assertGreater(os.path.getsize(os.path.join(WORK, "docs", "validation", "false-answers.png")), 1000)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
