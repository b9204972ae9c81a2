#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang + ASan + UBSan in build-fuzz and runs each for
# SECONDS (default 60). Seeds come from the project's own generator (fuzz_make_seeds); the corpus
# grows in build-fuzz/corpus/<target> across runs; a crash leaves build-fuzz/artifacts/<target>-*
# and makes the script fail. Usage: scripts/run-fuzz.sh [SECONDS] [TARGET...]
# The random seed is fixed (HCUT_FUZZ_SEED, default 1) so a CI run explores the same inputs each time;
# set HCUT_FUZZ_SEED=0 for a fresh random seed in long runs.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET="${1:-60}"
shift || true
BUILD="${HCUT_FUZZ_BUILD_DIR:-build-fuzz}"
JOBS="${JOBS:-2}"
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then
  TARGETS=(fuzz_load_obj fuzz_load_off fuzz_load_ply_ascii fuzz_load_ply_binary fuzz_load_stl_ascii
           fuzz_load_stl_binary fuzz_pipeline fuzz_geodesic)
fi

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD" -DHCUT_FUZZ=ON -DHCUT_BUILD_TESTS=OFF -DHCUT_BUILD_VIEWER=OFF \
    -DHCUT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build "$BUILD" --target fuzz_make_seeds "${TARGETS[@]}" -j"$JOBS"

SEEDS="$BUILD/seeds"
rm -rf "$SEEDS"
"$BUILD/fuzz_make_seeds" "$SEEDS" >/dev/null
mkdir -p "$BUILD/artifacts" "$BUILD/logs"

declare -A SEED_DIR=([fuzz_load_obj]=obj [fuzz_load_off]=off [fuzz_load_ply_ascii]=ply_ascii
  [fuzz_load_ply_binary]=ply_binary [fuzz_load_stl_ascii]=stl_ascii [fuzz_load_stl_binary]=stl_binary
  [fuzz_pipeline]=pipeline [fuzz_geodesic]=pipeline)
declare -A DICT=([fuzz_load_obj]=obj [fuzz_load_off]=off [fuzz_load_ply_ascii]=ply [fuzz_load_ply_binary]=ply
  [fuzz_load_stl_ascii]=stl [fuzz_load_stl_binary]=stl [fuzz_pipeline]=off [fuzz_geodesic]=off)

status=0
printf '%-22s %12s %10s %s\n' target executions exec/s result
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"
  mkdir -p "$corpus"
  cp -n "$SEEDS/${SEED_DIR[$t]}"/* "$corpus"/ 2>/dev/null || true
  maxlen=65536 timeout=10
  if [ "$t" = fuzz_pipeline ] || [ "$t" = fuzz_geodesic ]; then maxlen=32768 timeout=60; fi
  log="$BUILD/logs/$t.log"
  set +e
  ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1" UBSAN_OPTIONS="print_stacktrace=1" \
    "$BUILD/$t" "$corpus" -dict="tests/fuzz/${DICT[$t]}.dict" -max_total_time="$SECONDS_PER_TARGET" \
    -max_len="$maxlen" -timeout="$timeout" -rss_limit_mb=3072 -malloc_limit_mb=2048 -seed="${HCUT_FUZZ_SEED:-1}" \
    -artifact_prefix="$BUILD/artifacts/$t-" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  if [ $rc -eq 0 ]; then result=ok; else result="FAILED (exit $rc, see $log)"; status=1; fi
  printf '%-22s %12s %10s %s\n' "$t" "$execs" "$rate" "$result"
  if [ $rc -ne 0 ]; then
    # The finding itself, so that a CI log without the build directory still shows it.
    finding='ERROR: |runtime error|AlgorithmError|pipeline result wrong|invariant violated'
    finding+='|engine threw|engine refused|MMP .*wavefront|Test unit written'
    grep -n -m1 -A40 -E "$finding" "$log" | head -60 | sed 's/^/    /' || tail -40 "$log" | sed 's/^/    /'
    # The input itself (base64), so that it can be replayed from the CI log alone:
    # base64 -d > unit && build-fuzz/TARGET unit
    for unit in $(grep -o "Test unit written to [^ ]*" "$log" | sed 's/Test unit written to //'); do
      if [ -f "$unit" ] && [ "$(stat -c %s "$unit")" -le 40000 ]; then
        echo "    input $unit (base64):"
        base64 -w 120 "$unit" | sed 's/^/    /'
      fi
    done
  fi
done
exit $status
