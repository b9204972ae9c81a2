#!/usr/bin/env bash
# Installs the dependencies, builds hcut (Release) and opens the viewer on the bundled default model.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc 2>/dev/null || echo 2)"
exec ./build/hcut-view assets/double-torus.off "$@"
