#!/usr/bin/env bash
# Configures and builds rrrt in ./build (the release preset, ccache).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
export CCACHE_BASEDIR="$PWD"
cmake --preset release "$@" >/dev/null
cmake --build --preset release -j "$(nproc)"
