#!/usr/bin/env bash
# Runs each libFuzzer target of the asan preset for a bounded time (SEASTATE_FUZZ_SECONDS, default
# 60 s each; the two run side by side, one a core) from its seed corpus in tests/fuzz/<target>/.
# Fails on any crash, sanitizer report, leak, timeout (10 s per input) or memory blow-up (2 GB).
# An input that fails is saved as tests/fuzz/<target>/crash-* (or timeout-*, leak-*, oom-*):
# commit it with the fix, and the corpus replay tests (ctest --preset asan) keep it as a
# regression input. New interesting inputs go to build/asan/corpus/<target>/, not into the
# committed corpus.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${SEASTATE_FUZZ_SECONDS:-60}
build=build/asan
reports=$build/reports
mkdir -p "$reports"

fuzz() { # target: runs it and writes its report line; fails if the fuzzer found anything
  local target=$1 seeds=(tests/fuzz/$1) log=$reports/fuzz-$1.log failed=0 runs
  [[ $target == scenario ]] && seeds+=(tests/bad_inputs/scenarios)
  mkdir -p "$build/corpus/$target"
  # The CLI corpus names scenario files relative to the source folder, so fuzzing runs here.
  if ! ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "$build/tests/fuzz/seastate_fuzz_$target" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="tests/fuzz/$target/" \
      "$build/corpus/$target" "${seeds[@]}" > "$log" 2>&1; then
    failed=1
    echo "fuzz: $target FAILED; the input is in tests/fuzz/$target/ (log $log):"
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -20
  fi
  runs=$(grep -oP 'stat::number_of_executed_units:\s*\K[0-9]+' "$log" || echo 0)
  echo "fuzz $target: $runs executions in $seconds s$([[ $failed -eq 0 ]] || echo ', FAILED')" > \
    "$reports/fuzz-$target.txt"
  return $failed
}

echo "fuzz: scenario and cli for $seconds s each, side by side"
pids=()
for target in scenario cli; do
  fuzz "$target" &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do
  wait "$pid" || status=1
done
cat "$reports"/fuzz-scenario.txt "$reports"/fuzz-cli.txt
exit $status
