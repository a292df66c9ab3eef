#!/usr/bin/env bash
# ctest: `cmake --install` into a temporary prefix, then the examples built
# as a project of their own against the installed package
# (find_package(rrrt), rrrt::planning, rrrt::ompl) and run, on a scene the
# installed rrrt program generates, which it also draws.
# With PYTHON, the installed Python module too: found under the prefix's
# lib/python3.X/dist-packages and used on that scene.
# usage: install_test.sh BUILD_DIR SOURCE_DIR WORKDIR CXX_COMPILER [PYTHON]
set -euo pipefail
build=$1 src=$2 work=$3 cxx=$4 python=${5:-}
prefix=$work/prefix
rm -rf "$prefix" "$work/run"
mkdir -p "$work/run"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"

# The include layout of the source tree, and the quarantine: installed
# headers include only installed headers, the standard library, Eigen and
# (planning/ompl/ only) OMPL.
test -f "$prefix/include/planning/base/planner.h"
test -f "$prefix/include/planning/ompl/rrrt_as_ompl_planner.h"
config=$(find "$prefix" -name rrrtConfig.cmake)
test -n "$config" && test -f "$(dirname "$config")/rrrtConfigVersion.cmake"
python3 - "$prefix/include" <<'PY'
import os, re, sys
root = sys.argv[1]
bad, count = [], 0
for folder, _, files in os.walk(root):
    for name in files:
        path = os.path.join(folder, name)
        rel = os.path.relpath(path, root)
        count += 1
        for line in open(path):
            m = re.match(r'\s*#\s*include\s*([<"])([^>"]+)[>"]', line)
            if not m:
                continue
            kind, inc = m.groups()
            if kind == '"':
                ok = os.path.isfile(os.path.join(root, inc))
            else:
                ok = ("/" not in inc and "." not in inc) or inc.startswith("Eigen/") or \
                     (rel.startswith("planning/ompl/") and inc.startswith("ompl/"))
            if not ok:
                bad.append(f"{rel}: #include {kind}{inc}")
for b in bad:
    print("FAIL:", b)
print(count, "headers installed")
sys.exit(1 if bad or count == 0 else 0)
PY

export CCACHE_BASEDIR=$work
cmake -S "$src/examples" -B "$work/examples-build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache > "$work/configure.log"
cmake --build "$work/examples-build" -j2
"$prefix/bin/rrrt" datasets generate notch --scale 0.8 --out "$work/run/notch" --quiet
# exit 0 solved, 1 not solved in time: both mean it ran
status=0; "$work/examples-build/rrrt_plan_example" "$work/run/notch/notch.cfg" 20 || status=$?
test "$status" -le 1
"$work/examples-build/ompl_rrrt_example" "$work/run/notch/notch.cfg" --time 1 --runs 1 --log "$work/run/benchmark.log"
test -s "$work/run/benchmark.log"

# The OSMesa renderer module is installed and the installed program opens
# that one, beside it (LD_DEBUG=files names each object the loader opens).
test -n "$(find "$prefix" -name 'librrrt_osmesa.so')"
LD_DEBUG=files "$prefix/bin/rrrt" render "$work/run/notch/notch.cfg" --size 64x48 --out "$work/run/notch.png" \
  2> "$work/run/render.log" > /dev/null
test -s "$work/run/notch.png"
grep -F "file=$(cd "$prefix/bin" && pwd -P)/../" "$work/run/render.log" | grep -q "/rrrt/librrrt_osmesa.so"
# So is the FCL backend's module (in a build with FCL), opened only by a run
# on that backend.
if "$prefix/bin/rrrt" --version | grep -q "^  FCL "; then
  LD_DEBUG=files "$prefix/bin/rrrt" check "$work/run/notch/notch.cfg" --start --goal --backend fcl \
    2> "$work/run/fcl.log" > /dev/null
  grep -F "file=$(cd "$prefix/bin" && pwd -P)/../" "$work/run/fcl.log" | grep -q "/rrrt/librrrt_fcl.so"
fi

if [ -n "$python" ]; then
  module=$(dirname "$(find "$prefix" -name '_rrrt.cpython-*.so')")
  test -n "$module"
  PYTHONPATH=$(dirname "$module") "$python" - "$work/run/notch/notch.cfg" <<'PY'
import sys
import rrrt
p = rrrt.load_problem(sys.argv[1])
assert "dist-packages" in rrrt.__file__, rrrt.__file__
r = rrrt.plan(p, planner="rrrt", seed=1, max_iterations=50)
hits = p.backend("cgal").collide(rrrt.random_poses(p, 100, seed=1))
image = rrrt.render(p, size=(64, 48))
# the renderer module the installed Python module opened: the installed one
prefix = rrrt.__file__.split("/lib/python")[0]
maps = open("/proc/self/maps").read()
assert prefix + "/lib/python" in maps and "/rrrt/librrrt_osmesa.so" in maps, "renderer module not loaded"
loaded = [l.split()[-1] for l in maps.splitlines() if l.endswith("librrrt_osmesa.so")]
assert all(path.startswith(prefix) for path in loaded), loaded
print("installed module:", rrrt.__file__, "-", r.status, "-", int(hits.sum()), "of 100 poses collide -",
      image.shape, "image")
PY
fi
