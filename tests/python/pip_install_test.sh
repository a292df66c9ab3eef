#!/usr/bin/env bash
# ctest: `pip install --no-build-isolation .` from the checkout into a fresh
# virtual environment (with Debian's site packages, whose numpy serves),
# offline; then, from another folder, the environment's python imports rrrt
# from the environment, prints its version and plans, certifies and draws.
# usage: pip_install_test.sh SOURCE_DIR WORKDIR PYTHON SCENES_DIR
set -euo pipefail
src=$1 work=$2 python=$3 scenes=$4
rm -rf "$work" && mkdir -p "$work"
"$python" -m venv --system-site-packages "$work/venv"
(cd "$src" && "$work/venv/bin/pip" install --no-build-isolation --no-index . > "$work/pip.log" 2>&1) ||
  { tail -30 "$work/pip.log"; exit 1; }
cd "$work"
"$work/venv/bin/python" - "$work/venv" "$scenes/torus/torus.cfg" <<'PY'
import sys
import rrrt
venv, cfg = sys.argv[1], sys.argv[2]
assert rrrt.__file__.startswith(venv + "/lib/"), rrrt.__file__
print("rrrt", rrrt.__version__, "revision", rrrt.__revision__, "from", rrrt.__file__)
p = rrrt.load_problem(cfg)
r = rrrt.plan(p, seed=1)
assert r.solved and rrrt.certify(p, r.path)["verdict"] == "certified", r.summary
assert rrrt.render(p, path=r, size=(64, 48)).shape == (48, 64, 4)
# The FCL backend is a module beside the compiled one, as the renderer is.
assert p.backend("fcl").collide(rrrt.random_poses(p, 20, seed=1)).shape == (20,)
print(r.summary)
PY
