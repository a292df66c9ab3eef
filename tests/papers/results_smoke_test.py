#!/usr/bin/python3
"""Runs papers/results.py on a tiny grid (two generated problems, one seed,
a short limit, two baselines) and checks the shape of the page it writes
and of the README table it fills.
usage: results_smoke_test.py RRRT_EXE WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RRRT, WORK = sys.argv[1], sys.argv[2]
BEGIN, END = "<!-- results:begin (written by papers/results.py) -->", "<!-- results:end -->"


class ResultsSmoke(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(os.path.join(WORK, "docs"))
        cls.readme = os.path.join(WORK, "README.md")
        with open(cls.readme, "w") as f:
            f.write(f"# title\n\n{BEGIN}\nold table\n{END}\n\nafter\n")
        cls.page = os.path.join(WORK, "docs", "results.md")
        cls.proc = subprocess.run(
            [sys.executable, os.path.join(ROOT, "papers", "results.py"), "--rrrt", RRRT, "--problems", "torus,alpha",
             "--runs", "1", "--time-limit", "2", "--jobs", "2", "--baselines", "RRTConnect,RRT", "--out", cls.page,
             "--readme", cls.readme, "--work", os.path.join(WORK, "bench"), "--quiet"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)

    def read(self, path):
        with open(path) as f:
            return f.read()

    def test_page_has_header_tables_and_plots(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        page = self.read(self.page)
        for key in ("revision", "date", "machine", "command", "grid"):
            self.assertRegex(page, rf"(?m)^- {key}: \S", key)
        self.assertIn("--problems torus,alpha", page)
        self.assertRegex(page, r"(?m)^- machine: .*\b\d+ cores")
        self.assertEqual(len(re.findall(r"(?m)^\| \[(torus|alpha)\]\(#", page)), 2, page)
        for problem in ("torus", "alpha"):
            section = page.split(f"## {problem}\n", 1)[1].split("\n## ", 1)[0]
            rows = re.findall(r"(?m)^\| `(\S+)`", section)
            self.assertEqual(rows, ["portfolio", "omplapp:RRTConnect", "omplapp:RRT"], section)
            self.assertEqual(section.count("(best baseline)"), 1)
        for plot in ("times.png", "success.png"):
            self.assertIn(f"(results/{plot})", page)
            self.assertGreater(os.path.getsize(os.path.join(WORK, "docs", "results", plot)), 1000)

    def test_readme_table_is_replaced_between_the_markers(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        readme = self.read(self.readme)
        self.assertTrue(readme.startswith("# title\n\n" + BEGIN + "\n| problem |"), readme)
        self.assertTrue(readme.endswith(END + "\n\nafter\n"), readme)
        self.assertNotIn("old table", readme)
        self.assertEqual(len(re.findall(r"(?m)^\| \[(torus|alpha)\]\(docs/results\.md#(torus|alpha)\)", readme)), 2)

    def test_bad_options_exit_with_a_message(self):
        bad = subprocess.run([sys.executable, os.path.join(ROOT, "papers", "results.py"), "--rrrt", RRRT,
                              "--problems", "nope", "--out", os.path.join(WORK, "x.md"), "--readme", ""],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
        self.assertNotEqual(bad.returncode, 0)
        self.assertIn("unknown problem(s) nope", bad.stderr)
        self.assertFalse(os.path.exists(os.path.join(WORK, "x.md")))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
