#!/usr/bin/env bash
# ctest: `cpack -G DEB` makes the Debian package of the build; unpacked with
# dpkg-deb -x (no root, nothing installed on the machine), its rrrt runs
# --version, generates, plans and draws a scene, and its Python module
# imports and plans. Depends must name the Debian runtime libraries.
# usage: deb_package_test.sh BUILD_DIR WORKDIR [PYTHON]
set -euo pipefail
build=$1 work=$2 python=${3:-}
rm -rf "$work" && mkdir -p "$work"
(cd "$build" && cpack -G DEB -B "$work/cpack" > "$work/cpack.log")
deb=$(ls "$work"/cpack/rrrt_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "package: $(basename "$deb"); Depends: $depends"
for library in libassimp5 libfcl0.7 libompl16 libosmesa6 libpng16-16 libgmp10; do
  grep -q "$library" <<< "$depends" || { echo "FAIL: Depends lacks $library"; exit 1; }
done
dpkg-deb -x "$deb" "$work/root"
cd "$work"
rrrt=$work/root/usr/bin/rrrt
"$rrrt" --version | head -1 | grep -q -E '^rrrt [0-9.]+ \(revision '
"$rrrt" datasets generate torus --out torus --quiet
"$rrrt" plan torus/torus.cfg --seed 1 --quiet --path-out torus.path
"$rrrt" render torus/torus.cfg --path torus.path --size 64x48 --out torus.png > /dev/null
test -s torus.png
if [ -n "$python" ]; then
  test -f "$work"/root/usr/lib/python3/dist-packages/rrrt/_rrrt.cpython-*.so
  PYTHONPATH=$work/root/usr/lib/python3/dist-packages "$python" -c "
import rrrt
assert rrrt.__file__.startswith('$work/root/usr/lib/python3/dist-packages/'), rrrt.__file__
r = rrrt.plan(rrrt.load_problem('torus/torus.cfg'), seed=1)
assert r.solved, r.summary
print('python module', rrrt.__version__, 'from the package:', r.summary)
"
fi
echo "the unpacked package works"
