#!/usr/bin/env bash
# Prints what the test suite tried, from the reports its stages leave in build/*/reports/.
cd "$(dirname "$0")/.."

tests_line() { # "N tests passed of M" from a ctest log
  local log=$1
  if [[ -f $log ]]; then
    grep -oE '[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+' "$log" | tail -1
  else
    echo "not run"
  fi
}
show() { [[ -f $1 ]] && sed "s/^/${3:-}/" "$1" || echo "$2: not run"; }

echo
echo "==== SeaState test summary ===="
echo "ci tests:        $(tests_line build/ci/reports/ctest.log)"
echo "sanitizer tests: $(tests_line build/asan/reports/ctest.log) (ASan + UBSan, halt on error)"
echo "fuzz corpora:    $(tests_line build/fuzz/reports/ctest.log)"
show build/fuzz/reports/fuzz-scenario.txt "fuzz scenario"
show build/fuzz/reports/fuzz-cli.txt "fuzz cli"
show build/ci/reports/bad-inputs.txt "bad inputs (ci)" "ci "
show build/asan/reports/bad-inputs.txt "bad inputs (asan)" "asan "
show build/ci/reports/faults.txt "faults"
show build/ci/reports/soak-wind.txt "wind soak"
show build/ci/reports/soak-gui.txt "gui soak"
echo "==============================="
# One plain closing line over the three ctest runs.
passed=0
failed=0
for log in build/ci/reports/ctest.log build/asan/reports/ctest.log build/fuzz/reports/ctest.log; do
  line=$(tests_line "$log")
  if [[ $line =~ ([0-9]+)\ tests\ failed\ out\ of\ ([0-9]+) ]]; then
    failed=$((failed + BASH_REMATCH[1]))
    passed=$((passed + BASH_REMATCH[2] - BASH_REMATCH[1]))
  fi
done
echo "total: $passed passed, $failed failed"
