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
battery() { # "bad inputs: N tried, M passed" added up over the battery's shards in $1
  local tried=0 passed=0 shards=0 line
  for report in "$1"/bad-inputs-*.txt; do
    [[ -f $report ]] || continue
    line=$(cat "$report")
    if [[ $line =~ ([0-9]+)\ tried,\ ([0-9]+)\ passed ]]; then
      tried=$((tried + BASH_REMATCH[1]))
      passed=$((passed + BASH_REMATCH[2]))
      shards=$((shards + 1))
    fi
  done
  if [[ $shards -eq 0 ]]; then
    echo "$2bad inputs: not run"
  else
    echo "$2bad inputs: $tried tried, $passed passed ($shards shards)"
  fi
}

echo
echo "==== SeaState test summary ===="
echo "ci tests:        $(tests_line build/ci/reports/ctest.log)"
echo "sanitizer tests: $(tests_line build/asan/reports/ctest.log) (ASan + UBSan, halt on error; with the fuzz corpora)"
show build/asan/reports/fuzz-scenario.txt "fuzz scenario"
show build/asan/reports/fuzz-cli.txt "fuzz cli"
battery build/ci/reports "ci "
battery build/asan/reports "asan "
faults() { # "faults: N injected, M survived" added up over the fault tests' reports in $1
  local injected=0 survived=0 tests=0 line
  for report in "$1"/faults-*.txt; do
    [[ -f $report ]] || continue
    line=$(cat "$report")
    if [[ $line =~ ([0-9]+)\ injected,\ ([0-9]+)\ survived ]]; then
      injected=$((injected + BASH_REMATCH[1]))
      survived=$((survived + BASH_REMATCH[2]))
      tests=$((tests + 1))
    fi
  done
  if [[ $tests -eq 0 ]]; then
    echo "faults: not run"
  else
    echo "faults: $injected injected, $survived survived ($tests tests)"
  fi
}
faults build/ci/reports
show build/ci/reports/soak-wind.txt "wind soak"
show build/ci/reports/soak-gui.txt "gui soak"
echo "==============================="
# One plain closing line over the three ctest runs.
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
