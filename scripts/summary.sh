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
added_up() { # "WHAT: N FIRST, M SECOND" added up over the reports matching PATTERN
  # Usage: added_up PATTERN WHAT FIRST SECOND   (each report a line "...: N FIRST, M SECOND")
  local pattern=$1 what=$2 first=$3 second=$4 a=0 b=0 reports=0 line
  for report in $pattern; do
    [[ -f $report ]] || continue
    line=$(cat "$report")
    if [[ $line =~ ([0-9]+)\ $first,\ ([0-9]+)\ $second ]]; then
      a=$((a + BASH_REMATCH[1]))
      b=$((b + BASH_REMATCH[2]))
      reports=$((reports + 1))
    fi
  done
  if [[ $reports -eq 0 ]]; then
    echo "$what: not run"
  else
    echo "$what: $a $first, $b $second ($reports tests)"
  fi
}

echo
echo "==== SeaState test summary ===="
echo "ci tests:        $(tests_line build/ci/reports/ctest.log)"
echo "sanitizer tests: $(tests_line build/asan/reports/ctest.log) (ASan + UBSan, halt on error; with the fuzz corpora)"
show build/asan/reports/fuzz-scenario.txt "fuzz scenario"
show build/asan/reports/fuzz-cli.txt "fuzz cli"
added_up "build/ci/reports/bad-inputs-*.txt" "ci bad inputs" tried passed
added_up "build/asan/reports/bad-inputs-*.txt" "asan bad inputs" tried passed
added_up "build/ci/reports/faults-*.txt" faults injected survived
show build/ci/reports/soak-wind.txt "wind soak"
show build/ci/reports/soak-gui.txt "gui soak"
[[ -f build/ci/reports/tidy.txt ]] && tail -1 build/ci/reports/tidy.txt || echo "clang-tidy: not run"
echo "==============================="
# One plain closing line over the two ctest runs.
passed=0
failed=0
for log in build/ci/reports/ctest.log build/asan/reports/ctest.log; do
  line=$(tests_line "$log")
  if [[ $line =~ ([0-9]+)\ tests\ failed\ out\ of\ ([0-9]+) ]]; then
    failed=$((failed + BASH_REMATCH[1]))
    passed=$((passed + BASH_REMATCH[2] - BASH_REMATCH[1]))
  fi
done
echo "total: $passed passed, $failed failed"
