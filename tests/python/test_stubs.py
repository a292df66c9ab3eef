"""The type stubs (apps/python/rrrt/__init__.pyi) are what
apps/python/make_stubs.py writes from this module, Debian's mypy.stubtest
finds them consistent with the module, and mypy accepts typed code that
uses the package right and refuses code that does not."""
import os
import subprocess
import sys
import tempfile
import unittest

import rrrt
from rrrt_test_support import SOURCE_DIR

PYTHON_DIR = os.path.join(SOURCE_DIR, "apps", "python")
PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(rrrt.__file__)))


def run(*args, **kwargs):
    env = dict(os.environ, PYTHONPATH=PACKAGE_DIR, MYPYPATH=PACKAGE_DIR)
    return subprocess.run([sys.executable, *args], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=300, env=env, **kwargs)


def mypy(code):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "use_rrrt.py")
        with open(path, "w") as f:
            f.write(code)
        return run("-m", "mypy", "--strict", "--no-incremental", "--cache-dir", os.path.join(d, "cache"), path)


class Stubs(unittest.TestCase):
    def test_the_stubs_are_written_from_this_module(self):
        proc = run(os.path.join(PYTHON_DIR, "make_stubs.py"), "--check", os.path.join(PYTHON_DIR, "rrrt", "__init__.pyi"))
        self.assertEqual(proc.returncode, 0, proc.stdout)

    def test_the_package_ships_them(self):
        for name in ("__init__.pyi", "py.typed"):
            self.assertTrue(os.path.exists(os.path.join(os.path.dirname(rrrt.__file__), name)), name)

    def test_stubtest_finds_them_consistent(self):
        allowlist = os.path.join(PYTHON_DIR, "stubtest-allowlist.txt")
        proc = run("-m", "mypy.stubtest", "rrrt", "--allowlist", allowlist, cwd=tempfile.gettempdir())
        self.assertEqual(proc.returncode, 0, proc.stdout)

    def test_mypy_checks_code_against_them(self):
        good = mypy("import rrrt\n"
                    "p: rrrt.Problem = rrrt.load_problem('x.cfg')\n"
                    "r: rrrt.PlanResult = rrrt.plan(p, planner='rrrt', seed=3)\n"
                    "ok: bool = r.solved and r.certified\n"
                    "n: int = rrrt.random_poses(p, 10, 1).shape[0]\n")
        self.assertEqual(good.returncode, 0, good.stdout)
        bad = mypy("import rrrt\n"
                   "r = rrrt.plan(rrrt.load_problem('x.cfg'), seed='one')\n"
                   "s: int = r.summary\n")
        self.assertNotEqual(bad.returncode, 0, bad.stdout)
        self.assertIn('Argument "seed" to "plan" has incompatible type "str"', bad.stdout)
        self.assertIn('Incompatible types in assignment (expression has type "str", variable has type "int")',
                      bad.stdout)


if __name__ == "__main__":
    unittest.main()
