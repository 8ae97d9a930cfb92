#!/usr/bin/env bash
# Runs each libFuzzer target of the fuzz preset for a bounded time (SEASTATE_FUZZ_SECONDS, default
# 60 s each) from its seed corpus in tests/fuzz/<target>/. Fails on any crash, sanitizer report,
# leak, timeout (10 s per input) or memory blow-up (2 GB). An input that fails is saved as
# tests/fuzz/<target>/crash-* (or timeout-*, leak-*, oom-*): commit it with the fix, and the corpus
# replay tests (ctest --preset fuzz) keep it as a regression input. New interesting inputs go to
# build/fuzz/corpus/<target>/, not into the committed corpus.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${SEASTATE_FUZZ_SECONDS:-60}
reports=build/fuzz/reports
mkdir -p "$reports"
status=0
for target in scenario cli; do
  seeds=(tests/fuzz/$target)
  [[ $target == scenario ]] && seeds+=(tests/bad_inputs/scenarios)
  mkdir -p "build/fuzz/corpus/$target"
  log=$reports/fuzz-$target.log
  echo "fuzz: $target for $seconds s"
  # The CLI corpus names scenario files relative to the source folder, so fuzzing runs here.
  failed=0
  if ! ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      "build/fuzz/tests/fuzz/seastate_fuzz_$target" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="tests/fuzz/$target/" \
      "build/fuzz/corpus/$target" "${seeds[@]}" > "$log" 2>&1; then
    status=1
    failed=1
    echo "fuzz: $target FAILED; the input is in tests/fuzz/$target/ (log $log):"
    grep -E "ERROR|SUMMARY|Test unit written" "$log" | head -20
  fi
  runs=$(grep -oP 'stat::number_of_executed_units:\s*\K[0-9]+' "$log" || echo 0)
  echo "fuzz $target: $runs executions in $seconds s$([[ $failed -eq 0 ]] || echo ', FAILED')" |
    tee "$reports/fuzz-$target.txt"
done
exit $status
