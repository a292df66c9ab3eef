#!/usr/bin/python3
"""Runs papers/reproduce.py at the smallest settings and checks that the
report holds every table and figure, with one run per cell.
usage: reproduce_smoke_test.py RRRT_EXE WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RRRT, WORK = sys.argv[1], sys.argv[2]


class ReproduceSmoke(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        cls.out = os.path.join(WORK, "report")
        cls.proc = subprocess.run(
            [sys.executable, os.path.join(ROOT, "papers", "reproduce.py"), "--rrrt", RRRT, "--out", cls.out,
             "--work", os.path.join(WORK, "raw"), "--runs", "1", "--time-limit", "1", "--scale-runs", "1",
             "--scale-time-limit", "1", "--ompl", "RRTConnect", "--quiet"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)

    def test_exit_and_files(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        for name in ("report.md", "table1.csv", "table4.csv", "fig6-notch-rrrt.png", "fig6-notch-rrt.png"):
            self.assertTrue(os.path.getsize(os.path.join(self.out, name)) > 0, name)
        self.assertFalse(os.path.exists(self.out + ".tmp"))

    def test_tables(self):
        report = open(os.path.join(self.out, "report.md")).read()
        for heading in ("## Table I", "## Table III", "## Table IV", "## Figure 6", "## Headline"):
            self.assertIn(heading, report)
        # Every planner's Table I row has one run per benchmark.
        for planner in ("rrrt", "rrt", "birrrt", "ompl:RRTConnect"):
            row = [l for l in report.splitlines() if l.startswith(f"| {planner}: solved")]
            self.assertEqual(len(row), 1, planner)
            self.assertEqual(len(re.findall(r"\b[01]/1, ", row[0])), 4, row[0])
        # Table IV has the eight scales, one run each, for both planners.
        for label in ("basic RRT", "RRRT"):
            row = [l for l in report.splitlines() if l.startswith(f"| {label}: solved")]
            self.assertEqual(len(row), 1, label)
            self.assertEqual(len(re.findall(r"\b[01]/1, ", row[0])), 8, row[0])
        rows = open(os.path.join(self.out, "table4.csv")).read().splitlines()
        self.assertEqual(len(rows), 2 + 16)  # the comment line, the header, 8 scales x 2 planners


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
