#!/usr/bin/env bash
# Installs the dependencies, builds hcut (Release) and runs the whole test suite; then builds the
# engine's tests again with AddressSanitizer + UndefinedBehaviorSanitizer and runs them.
# This is README's test command and what .ci/run calls: every test, the ones labelled `slow` too (the
# fast suite for development is `ctest --test-dir build -j2 -LE slow`, see README).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

./scripts/install-deps.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHCUT_WERROR=ON  # warnings are errors here (issue 19)
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900

# Sanitizer build: engine and CLI tests (the viewer runs in the Release pass above under Xvfb).
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHCUT_SANITIZE=ON \
      -DHCUT_BUILD_VIEWER=OFF -DHCUT_BUILD_BENCH=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1800

# ThreadSanitizer on the worker-thread and cancellation tests.
./scripts/run-tsan.sh

# A short libFuzzer run per loader and for the whole pipeline (longer runs: see README).
./scripts/run-fuzz.sh "${HCUT_FUZZ_SECONDS:-30}"
