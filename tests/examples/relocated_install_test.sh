#!/usr/bin/env bash
# ctest: an installed rrrt needs neither the checkout nor the build folder.
# `cmake --install` into a temporary prefix, the prefix moved elsewhere; no
# installed file holds a path of the checkout or of the build folder
# (strings); then, in a mount namespace where both folders are hidden under
# empty tmpfs mounts, the moved program runs from another folder:
# --version, datasets generate, plan, render and a bench with its plots, and
# the moved Python module imports and plans.
# Needs root (for the mount namespace): skipped (exit 77) otherwise, unless
# CI=true, where that fails.
# usage: relocated_install_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -euo pipefail
build=$(cd "$1" && pwd -P) src=$(cd "$2" && pwd -P) python=${3:-}
if [ "$(id -u)" != 0 ] || ! command -v unshare > /dev/null; then
  echo "relocated_install_test: needs root and unshare to hide the checkout"
  [ "${CI:-}" = true ] && exit 1
  exit 77
fi
work=$(mktemp -d /tmp/rrrt-relocated.XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
mv "$work/prefix" "$work/moved"
prefix=$work/moved

# No installed file names the checkout or the build folder.
found=0
while IFS= read -r -d '' file; do
  if strings "$file" | grep -q -F -e "$src" -e "$build"; then
    echo "FAIL: $file holds a path of $src or $build:"
    strings "$file" | grep -F -e "$src" -e "$build" | head -3
    found=1
  fi
done < <(find "$prefix" -type f -print0)
[ "$found" = 0 ]
echo "no installed file of $(find "$prefix" -type f | wc -l) names $src or $build"

module=""
[ -n "$python" ] && module=$(dirname "$(dirname "$(find "$prefix" -name '_rrrt.cpython-*.so' | head -1)")")
# Everything below runs with the checkout and the build folder out of reach.
unshare --mount bash -euo pipefail -s "$prefix" "$src" "$build" "$work" "$python" "$module" <<'SH'
prefix=$1 src=$2 build=$3 work=$4 python=$5 module=$6
mount -t tmpfs none "$src"
case "$build/" in "$src"/*) ;; *) mount -t tmpfs none "$build" ;; esac
test -z "$(ls -A "$src")"
mkdir "$work/run" && cd "$work/run"
rrrt=$prefix/bin/rrrt
"$rrrt" --version | tee version.txt
grep -q -E '^rrrt [0-9]+\.[0-9]+\.[0-9]+ \(revision [0-9a-f]+(-dirty)?\)$' <(head -1 version.txt)
grep -q '^  CGAL ' version.txt
"$rrrt" datasets generate torus --out torus --quiet
"$rrrt" plan torus/torus.cfg --seed 1 --quiet --path-out torus.path
"$rrrt" render torus/torus.cfg --path torus.path --size 64x48 --out torus.png > /dev/null
test -s torus.png
"$rrrt" bench torus/torus.cfg --planners rrt --runs 1 --time-limit 10 --quiet --out bench > bench.log
test -s bench/results.csv && test -s bench/times.png && test -s bench/success.png
# Videos and the 3D page need nothing outside the install either: not even
# Debian's three.js, which the program carries.
if [ -d /usr/share/javascript/three ]; then mount -t tmpfs none /usr/share/javascript/three; fi
"$rrrt" view torus/torus.cfg --path torus.path --out torus.html > /dev/null
grep -q 'REVISION="111"' torus.html
if "$rrrt" render torus/torus.cfg --path torus.path --animate torus.mp4 --size 64x48 --fps 10 --duration 0.5 \
    --quiet 2> animate.err; then
  test -s torus.mp4
else
  grep -q 'RRRT_WITH_FFMPEG=OFF' animate.err
fi
if [ -n "$python" ]; then
  PYTHONPATH=$module "$python" -c "
import rrrt
p = rrrt.load_problem('torus/torus.cfg')
r = rrrt.plan(p, planner='rrrt', seed=1)
assert r.solved, r.summary
assert rrrt.render(p, size=(64, 48)).shape == (48, 64, 4)
assert 'REVISION=\"111\"' in rrrt.view(p).html
print('python module', rrrt.__version__, rrrt.__revision__, 'from', rrrt.__file__)
"
fi
echo "the moved install ran with $src hidden"
SH
