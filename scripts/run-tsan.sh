#!/usr/bin/env bash
# ThreadSanitizer build (build-tsan, -DHCUT_TSAN=ON) of the tests that run the pipeline on a worker
# thread with cancellation, and their run: run_pipeline's own cancellation tests (test_reliability) and,
# with the viewer, the viewer's Worker running its compute job under cancellation (test_cancellation)
# and test_viewer's worker tests. Fails on any data race (TSAN halt_on_error).
# Usage: scripts/run-tsan.sh
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${HCUT_TSAN_BUILD_DIR:-build-tsan}"
JOBS="${JOBS:-2}"
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S . -B "$BUILD" -DHCUT_TSAN=ON -DHCUT_BUILD_VIEWER=OFF -DHCUT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
targets=(test_reliability)
# The viewer's worker tests need no GL for the worker part (its GL-free libraries); they are built
# when the viewer is configured.
if [ -f tests/viewer/CMakeLists.txt ] && grep -q test_viewer tests/viewer/CMakeLists.txt; then
  cmake -S . -B "$BUILD" -DHCUT_BUILD_VIEWER=ON >/dev/null
  targets+=(test_cancellation test_viewer)
fi
cmake --build "$BUILD" --target "${targets[@]}" -j"$JOBS"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
status=0
"$BUILD/test_reliability" --gtest_filter='Cancellation.*' || status=1
if [[ " ${targets[*]} " == *" test_viewer "* ]]; then
  "$BUILD/test_cancellation" || status=1
  # Only the worker / cancellation / job tests: rendering tests need a display and are not threaded.
  xvfb=""
  if command -v xvfb-run >/dev/null 2>&1; then xvfb="xvfb-run -a"; fi
  $xvfb "$BUILD/test_viewer" --gtest_filter='*Worker*:*worker*:*Cancel*:*cancel*:*Job*' || status=1
fi
exit $status
