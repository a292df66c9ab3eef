#!/usr/bin/env bash
# Installs the Debian 12 packages rrrt needs (run as root). Idempotent: does
# nothing when everything is already installed.
set -euo pipefail
packages=(
  build-essential cmake ccache pkg-config git
  libeigen3-dev libboost-dev libcgal-dev libgmp-dev libmpfr-dev libfast-float-dev
  libassimp-dev libfcl-dev libbullet-dev libompl-dev ompl-demos
  libosmesa6-dev libpng-dev
  libgtest-dev libbenchmark-dev
  nlohmann-json3-dev python3-matplotlib pybind11-dev python3-numpy
  python3-mypy python3-venv python3-pip python3-setuptools python3-wheel dpkg-dev
  libboost-filesystem-dev
  clang clang-format libclang-rt-14-dev
  slurm-wlm munge
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev ffmpeg libjs-three chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
