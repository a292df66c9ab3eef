#!/usr/bin/env bash
# Fuzz smoke step (issue #9): every libFuzzer target of build-asan (built by
# .ci/sanitize.sh asan) runs for RRRT_FUZZ_SECONDS (default 20) from its seed
# corpus: tests/fuzz/corpus/NAME plus the corpus files of tests/bad_inputs
# with the matching extension. A crash, sanitizer report, uncaught exception,
# hang (> 10 s per input) or allocation beyond 2 GB fails the step; the input
# is kept in build-asan/fuzz-artifacts/ (turn it into a regression case in
# tests/bad_inputs). Longer runs: RRRT_FUZZ_SECONDS=3600 bash .ci/fuzz-smoke.sh [NAME...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${RRRT_FUZZ_SECONDS:-20}"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(off obj stl ply dae problem path)
artifacts="$PWD/build-asan/fuzz-artifacts"
mkdir -p "$artifacts"
export ASAN_OPTIONS="detect_leaks=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
declare -A extension=([off]=off [obj]=obj [stl]=stl [ply]=ply [dae]=dae [problem]=cfg [path]=path)
status=0
for name in "${targets[@]}"; do
  exe="build-asan/fuzz/rrrt_fuzz_$name"
  [ -x "$exe" ] || { echo "fuzz-smoke: $exe is missing (run bash .ci/sanitize.sh asan)"; exit 2; }
  work="$(mktemp -d)"
  cp tests/fuzz/corpus/"$name"/* "$work"/
  find tests/bad_inputs -name "*.${extension[$name]}" -exec cp {} "$work"/ \;
  seeds="$(ls "$work" | wc -l)"
  if "$exe" "$work" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
      -artifact_prefix="$artifacts/$name-" -print_final_stats=1 > "build-asan/fuzz-$name.log" 2>&1; then
    runs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-asan/fuzz-$name.log" | grep -o '[0-9]*$')"
    cov="$(grep -o 'cov: [0-9]*' "build-asan/fuzz-$name.log" | tail -1)"
    echo "fuzz-smoke: $name: ok, ${runs:-?} inputs in ${seconds} s from $seeds seeds, $cov, corpus now $(ls "$work" | wc -l)"
  else
    echo "fuzz-smoke: $name: FAILED (log build-asan/fuzz-$name.log, input in $artifacts):"
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written|deadly signal|timeout' "build-asan/fuzz-$name.log" | head -20
    status=1
  fi
  rm -rf "$work"
done
exit "$status"
