#!/usr/bin/env bash
# Installs every Debian 12 package hcut needs to build, test and benchmark. Idempotent: packages
# already present are skipped by apt, so README commands and .ci/run can all call it.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libopenmesh-dev libtinyobjloader-dev libglfw3-dev libimgui-dev libglm-dev libstb-dev libeigen3-dev libsuitesparse-dev
  zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  xvfb xauth xdotool libgl1-mesa-dri libglx-mesa0 libgl-dev libegl-dev
  clang libclang-rt-14-dev
  python3 python3-dev python3-numpy python3-pytest pybind11-dev dpkg-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
