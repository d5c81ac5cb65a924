#!/usr/bin/env bash
# Reliability checks of issue 10, after scripts/test.sh in CI (.ci/run):
#  sanitize  the whole project and test suite built with -DSPUDLAB_SANITIZE=address,undefined
#            (gcc, build-asan/) and run under CTest; any ASan/UBSan/LSan report fails its test.
#  fuzz      the libFuzzer targets of tests/fuzz (clang, build-fuzz/), each run for
#            FUZZ_SECONDS (default 60) on its seed corpus, JOBS at a time; any crash, hang, leak or
#            sanitizer report fails. Crash inputs are kept in build-fuzz/fuzz-runs/<target>/.
# Usage: scripts/reliability.sh [all|sanitize|fuzz]   (JOBS=N to limit parallel jobs)
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
jobs="${JOBS:-$(nproc)}"
fuzz_seconds="${FUZZ_SECONDS:-60}"
scripts/install-deps.sh

# No suppressions: every report is SpudLab's to fix.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

if [ "$what" = all ] || [ "$what" = sanitize ]; then
  echo "reliability: sanitizer build (address,undefined) in build-asan/" >&2
  start=$SECONDS
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
    -DSPUDLAB_SANITIZE=address,undefined -DSPUDLAB_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1"
  # The whole suite: the two longest diagnosis cases (DiagnoseCli.DemoCampaignsHullJoint,
  # GyroLowPass) were left out while they took 5-10 min each here; 54 and 60 s since the
  # diagnosis's fits dropped Ceres's line search (2026-12-19). The suite: ~10 min on 2 cores.
  QT_QPA_PLATFORM=offscreen ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800
  unset ASAN_OPTIONS
  echo "reliability: sanitizer build and tests took $((SECONDS - start)) s" >&2
fi

if [ "$what" = all ] || [ "$what" = fuzz ]; then
  echo "reliability: libFuzzer targets in build-fuzz/, ${fuzz_seconds} s each" >&2
  start=$SECONDS
  CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DSPUDLAB_FUZZ=ON \
    -DBUILD_TESTING=OFF -DSPUDLAB_BUILD_BENCH=OFF -DSPUDLAB_BUILD_GUI=OFF >/dev/null
  cmake --build build-fuzz --target spudlab_fuzz -j "$jobs"
  shared="$(cmake -L -N build-fuzz | sed -n 's/^SPUDLAB_SHARED_DIR:PATH=//p')"
  # One target per core at a time: each still gets its FUZZ_SECONDS on one core (libFuzzer
  # runs one worker), and five targets no longer take five times as long on two cores.
  fuzz_one() {
    local t="$1" run="build-fuzz/fuzz-runs/$1"
    rm -rf "$run"
    mkdir -p "$run/corpus" "$run/artifacts" "$run/scratch"
    local seeds=("tests/fuzz/corpus/$t" "tests/data/bad")
    if [ "$t" = scope_csv ] && [ -d "$shared/realdata/scope-csv" ]; then seeds+=("$shared/realdata/scope-csv"); fi
    if SPUDLAB_FUZZ_SCRATCH="$PWD/$run/scratch" "build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$fuzz_seconds" -timeout=25 -max_len=16384 \
         -print_final_stats=1 -artifact_prefix="$run/artifacts/" "$run/corpus" "${seeds[@]}" >"$run/log.txt" 2>&1; then
      local stats
      stats="$(sed -n 's/^stat::number_of_executed_units: */executions /p; s/^stat::average_exec_per_sec: */exec\/s /p' "$run/log.txt" | paste -sd' ')"
      echo "reliability: fuzz_$t ok ($stats)" >&2
    else
      echo "reliability: fuzz_$t FAILED; the end of its log ($run/log.txt):" >&2
      tail -n 60 "$run/log.txt" >&2
      touch "$run/FAILED"
    fi
  }
  targets=(scope_csv session_json static_tables wav vlab_case)
  for t in "${targets[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    fuzz_one "$t" &
  done
  wait
  failed=()
  for t in "${targets[@]}"; do
    if [ -e "build-fuzz/fuzz-runs/$t/FAILED" ]; then failed+=("$t"); fi
  done
  echo "reliability: fuzzing took $((SECONDS - start)) s" >&2
  if [ ${#failed[@]} -gt 0 ]; then
    echo "reliability: fuzz targets with findings: ${failed[*]} (inputs in build-fuzz/fuzz-runs/<target>/artifacts/)" >&2
    exit 1
  fi
fi
echo "reliability: all checks passed" >&2
