"""What the Python tests share: where things are (ctest passes them in the
environment, see tests/CMakeLists.txt), the shared-data rule of
tests/support/shared_data.h, and running the rrrt program."""
import os
import subprocess
import unittest

SOURCE_DIR = os.environ["RRRT_SOURCE_DIR"]
SCENES_DIR = os.environ["RRRT_SCENES_DIR"]
OMPLAPP_DIR = os.environ["RRRT_OMPLAPP_DIR"]
RRRT_EXE = os.environ["RRRT_EXE"]
BAD_INPUTS = os.path.join(SOURCE_DIR, "tests", "bad_inputs")
GOOD_CFG = os.path.join(BAD_INPUTS, "good", "good.cfg")
NOTCH_CFG = os.path.join(SCENES_DIR, "notch", "notch.cfg")


def require_shared(test, path):
    """Skips `test` unless `path` exists; under CI=true a missing file fails."""
    if os.path.exists(path):
        return path
    if os.environ.get("CI") == "true":
        test.fail(f"shared data missing under CI=true: {path}")
    raise unittest.SkipTest(f"shared data not found (needs ../shared): {path}")


def omplapp(test, name):
    return require_shared(test, os.path.join(OMPLAPP_DIR, name))


def run_rrrt(*args):
    """Runs the rrrt program; returns (exit status, stdout, stderr)."""
    proc = subprocess.run([RRRT_EXE, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
    return proc.returncode, proc.stdout, proc.stderr


def cube(centre=(0.0, 0.0, 0.0), half=0.5):
    """A closed, outward-oriented cube: (8, 3) vertices, (12, 3) faces."""
    import numpy as np
    c = np.asarray(centre, dtype=float)
    v = np.array([[x, y, z] for x in (-half, half) for y in (-half, half) for z in (-half, half)]) + c
    f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return v, f


def manifest(kind):
    """The bad-input corpus cases of `kind`: (input path, expected text, file to be named)."""
    out = []
    with open(os.path.join(BAD_INPUTS, "manifest.txt")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            fields = [x.strip() for x in line.split("|")]
            if fields[0] != kind:
                continue
            names = fields[1]
            for extra in fields[3:]:
                if extra.startswith("names="):
                    names = extra[len("names="):]
            out.append((os.path.join(BAD_INPUTS, fields[1]), fields[2], os.path.join(BAD_INPUTS, names)))
    return out
