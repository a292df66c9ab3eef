#!/usr/bin/env bash
# Configures and builds rrrt in ./build (Release, ccache).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
export CCACHE_BASEDIR="$PWD"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "$(nproc)"
