#!/usr/bin/env bash
# Sanitizer runs, each in its own build folder (CMakePresets.json), with ccache:
#   build-asan  clang, AddressSanitizer + UBSan (UB fatal), -O1 with
#               assertions on, plus the libFuzzer targets (.ci/fuzz-smoke.sh
#               runs them): the geometry, datasets and planning unit tests.
#   build-tsan  gcc, ThreadSanitizer on the collision backends, the planning
#               library and the rrrt program: one backend (exact and FCL)
#               queried from four threads, path certification on two
#               threads, and `rrrt bench --jobs 2` on a tiny matrix.
# Usage: bash .ci/sanitize.sh [asan|tsan]... (default both). Expects ./build
# (the Release build of .ci/build.sh) for the benchmark scene of the TSan run.
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="$PWD"
# -g builds: do not hash the working directory, so a fresh clone elsewhere hits the cache.
export CCACHE_NOHASHDIR=1
jobs="$(nproc)"
steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(asan tsan)
seconds() { date +%s; }

run_asan() {
  local t0; t0="$(seconds)"
  cmake --preset asan >/dev/null
  cmake --build build-asan -j "$jobs" --target rrrt_geometry_tests rrrt_datasets_tests rrrt_planning_tests rrrt_fuzzers
  local t1; t1="$(seconds)"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
  # Everything but the test that reads the scenes the rrrt program generates
  # (not built here).
  # Planning: all but the two tests that must plan through a slot within a
  # wall-clock budget (ASan makes them several times slower; the Release run
  # covers them).
  local pids=() failed=0
  (build-asan/tests/rrrt_geometry_tests --gtest_brief=1 > build-asan/geometry-tests.log 2>&1 &&
   build-asan/tests/rrrt_planning_tests --gtest_brief=1 \
     --gtest_filter='-Rrrt.SolvesANarrowSlot*:Bidirectional.TwoTreesJoinThroughTheSlot*' \
     > build-asan/planning-tests.log 2>&1) & pids+=($!)
  build-asan/tests/rrrt_datasets_tests --gtest_brief=1 \
    --gtest_filter='-Scenes.BuildGeneratedTheDefaultScenes' > build-asan/datasets-tests.log 2>&1 & pids+=($!)
  for p in "${pids[@]}"; do wait "$p" || failed=1; done
  for log in build-asan/{geometry,datasets,planning}-tests.log; do
    echo "== $log"; grep -E '^\[  (PASSED|FAILED|SKIPPED) |^\[==========\]|ERROR: (Address|Leak)Sanitizer|runtime error' "$log" || true
  done
  if [ "$failed" != 0 ]; then
    echo "sanitize: ASan/UBSan unit tests FAILED (logs in build-asan/*-tests.log)"; exit 1
  fi
  echo "sanitize: asan build $((t1 - t0)) s, tests $(( $(seconds) - t1 )) s"
}

run_tsan() {
  local t0; t0="$(seconds)"
  # gcc with the Release flags, and only the collision backends (rrrt_geometry)
  # and the rrrt program (bench's worker threads) instrumented: every other
  # object compiles exactly as in ./build, so ccache has it already.
  cmake --preset tsan >/dev/null
  cmake --build build-tsan -j "$jobs" --target rrrt rrrt_geometry_tests rrrt_planning_tests
  local t1; t1="$(seconds)"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
  build-tsan/tests/rrrt_geometry_tests --gtest_filter='ConcurrentQueries.*'
  # Path certification on two threads (MotionCertifier::certify_in_order),
  # the background certifier beside the search, and the portfolio's members
  # racing on one backend.
  build-tsan/tests/rrrt_planning_tests \
    --gtest_filter='MotionCertifier.*:BackgroundCertifier.*:TreePlanner.Background*:Portfolio.*'
  local out; out="$(mktemp -d)"
  # A tiny matrix: 2 problems x 2 planners x 2 seeds, each run an iteration
  # budget; the bench process's worker threads and every child run under TSan.
  build-tsan/apps/rrrt bench tests/bad_inputs/good/good.cfg build/scenes/notch/notch.cfg --planners rrt,rrrt,portfolio \
    --runs 2 --jobs 2 --time-limit 120 --plan-args "--max-iterations 200" --no-plots --quiet --out "$out/bench"
  local bad
  bad="$(grep -c -E ',(crashed|killed|error),' "$out/bench/results.csv" || true)"
  if grep -l 'ThreadSanitizer' "$out"/bench/runs/*.log 2>/dev/null; then
    echo "sanitize: ThreadSanitizer reports in the bench runs above"; exit 1
  fi
  if [ "$bad" != 0 ]; then
    cat "$out/bench/results.csv"; echo "sanitize: $bad bench runs crashed or failed under TSan"; exit 1
  fi
  rm -rf "$out"
  echo "sanitize: tsan build $((t1 - t0)) s, runs $(( $(seconds) - t1 )) s"
}

for step in "${steps[@]}"; do
  case "$step" in
    asan) run_asan ;;
    tsan) run_tsan ;;
    *) echo "sanitize: unknown step '$step' (expected asan or tsan)"; exit 2 ;;
  esac
done
