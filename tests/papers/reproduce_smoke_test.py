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
OMPLAPP_ALPHA = os.path.join(os.path.dirname(ROOT), "shared", "datasets", "omplapp", "alpha-1.0.cfg")


class ReproduceSmoke(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        cls.out = os.path.join(WORK, "report")
        # --out and --work relative to the working folder: the report must name them so.
        cls.proc = subprocess.run(
            [sys.executable, os.path.join(ROOT, "papers", "reproduce.py"), "--rrrt", RRRT, "--out", "report",
             "--work", "raw", "--runs", "1", "--time-limit", "1", "--scale-runs", "1",
             "--scale-time-limit", "1", "--alpha-time-limit", "1", "--ompl", "RRTConnect", "--baseline", "RRTConnect", "--quiet"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600, cwd=WORK)

    def test_exit_and_files(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        for name in ("report.md", "table1.csv", "table4.csv", "sweep-torus.csv", "sweep-flange.csv",
                     "fig6-notch-rrrt.png", "fig6-notch-rrt.png"):
            self.assertTrue(os.path.getsize(os.path.join(self.out, name)) > 0, name)
        self.assertFalse(os.path.exists(self.out + ".tmp"))

    def read(self, name):
        with open(os.path.join(self.out, name)) as f:
            return f.read()

    def report(self):
        return self.read("report.md")

    def section(self, heading):
        report = self.report()
        self.assertIn(heading, report)
        return report.split(heading, 1)[1].split("\n## ", 1)[0].splitlines()

    def test_tables(self):
        report = self.report()
        for heading in ("## Table I", "## Table III", "## Table IV", "## Sweep: torus", "## Sweep: flange",
                        "## Figure 6", "## Headline"):
            self.assertIn(heading, report)
        # Every planner's Table I row has one run per column: the four generated scenes, and OMPL.app's
        # alpha 1.0 and 1.5 when the shared data is there.
        table1 = self.section("## Table I")
        columns = 6 if os.path.isfile(OMPLAPP_ALPHA) else 4
        self.assertEqual(table1[2].count("|"), columns + 2, table1[2])
        for planner in ("rrrt", "rrt", "birrrt", "ompl:RRTConnect", "omplapp:RRTConnect"):
            row = [l for l in table1 if l.startswith(f"| {planner}: solved")]
            self.assertEqual(len(row), 1, planner)
            self.assertEqual(len(re.findall(r"\b[01]/1, ", row[0])), columns, row[0])
        self.assertEqual(os.path.isfile(OMPLAPP_ALPHA), "alpha 1.0 (OMPL.app)" in table1[2], table1[2])
        # alpha 1.0 runs RRRT, basic RRT and bidirectional RRRT with its own limit, in a grid of its own.
        self.assertEqual(os.path.isfile(OMPLAPP_ALPHA), os.path.isfile(os.path.join(self.out, "table1-alpha-1.0.csv")))
        self.assertEqual(os.path.isfile(OMPLAPP_ALPHA), "at most 1 s for rrrt, rrt, birrrt on alpha 1.0" in report)
        # Table IV has the eight scales, each sweep its five clearances, one run each, for both planners.
        for heading, settings in (("## Table IV", 8), ("## Sweep: torus", 5), ("## Sweep: flange", 5)):
            lines = self.section(heading)
            for label in ("basic RRT", "RRRT"):
                row = [l for l in lines if l.startswith(f"| {label}: solved")]
                self.assertEqual(len(row), 1, label)
                self.assertEqual(len(re.findall(r"\b[01]/1, ", row[0])), settings, row[0])
            if heading.startswith("## Sweep"):
                self.assertIn("datasets generate", "\n".join(lines))  # the commands
        rows = self.read("table4.csv").splitlines()
        self.assertEqual(len(rows), 2 + 16)  # the comment line, the header, 8 scales x 2 planners

    def test_no_machine_folders(self):
        # Files are named relative to the project or as given on the command line (here only --rrrt is
        # absolute): no other folder of this machine appears.
        report = self.report().replace(RRRT, "RRRT")
        self.assertNotIn(os.path.abspath(WORK), report)
        self.assertNotIn(ROOT + os.sep, report)
        self.assertIn("--out raw/sweep-torus", report)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
