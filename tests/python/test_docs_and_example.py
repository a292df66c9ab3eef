"""help() shows the module's documentation, and the example script runs."""
import os
import pydoc
import subprocess
import sys
import tempfile
import unittest

import rrrt
from rrrt_test_support import GOOD_CFG, SOURCE_DIR


class Docs(unittest.TestCase):
    def test_every_call_is_documented(self):
        text = pydoc.render_doc(rrrt, renderer=pydoc.plaintext)
        self.assertIn("x y z qx qy qz qw", text)
        for name in ("load_problem", "load_mesh", "load_path", "save_path", "random_poses", "check_path", "certify",
                     "plan", "render", "validate", "validate_suite"):
            doc = getattr(rrrt, name).__doc__
            self.assertTrue(doc and len(doc) > 80, name)
            self.assertIn(name, text)
        for cls, methods in ((rrrt.Backend, ("collide", "distance", "contacts")), (rrrt.Mesh, ("stats",)),
                             (rrrt.Scene, ("backend",)), (rrrt.Problem, ("backend",)), (rrrt.PlanResult, ())):
            self.assertTrue(cls.__doc__, cls.__name__)
            for m in methods:
                self.assertGreater(len(getattr(cls, m).__doc__), 80, f"{cls.__name__}.{m}")
        self.assertIn("GIL", rrrt.Backend.__doc__)


class Example(unittest.TestCase):
    def test_success_over_time(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "success.png")
            proc = subprocess.run(
                [sys.executable, os.path.join(SOURCE_DIR, "examples", "python_success_over_time.py"), GOOD_CFG,
                 "--planners", "rrt,rrrt", "--seeds", "2", "--time-limit", "20", "--out", out],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300, env=os.environ.copy())
            self.assertEqual(proc.returncode, 0, proc.stderr)
            for planner in ("rrt", "rrrt"):
                self.assertIn(f"{planner} on corpus: 2 of 2 seeds solved and certified", proc.stdout)
            self.assertIn("certify(): certified", proc.stdout)
            with open(out, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    unittest.main(verbosity=2)
