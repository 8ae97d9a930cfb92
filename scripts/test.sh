#!/usr/bin/env bash
# Installs what is missing, then builds and runs the whole test suite: the CI preset (release,
# warnings are errors; every ctest label except bench, including the bad-input battery, the
# faults during `seastate run` and the soak tests), the sanitizer preset (AddressSanitizer +
# UndefinedBehaviorSanitizer on the core, vis and cli tests; any report fails), and the fuzz
# preset (libFuzzer: the corpora replayed, then each fuzzer for SEASTATE_FUZZ_SECONDS, default 60).
# Ends with a summary of what was tried (scripts/summary.sh), also when a stage failed.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
rm -rf build/ci/reports build/asan/reports build/fuzz/reports
trap 'scripts/summary.sh' EXIT

mkdir -p build/ci/reports build/asan/reports build/fuzz/reports
cmake --preset ci
cmake --build --preset ci
ctest --preset ci "$@" 2>&1 | tee build/ci/reports/ctest.log

cmake --preset asan
cmake --build --preset asan
ctest --preset asan "$@" 2>&1 | tee build/asan/reports/ctest.log

cmake --preset fuzz
cmake --build --preset fuzz
ctest --preset fuzz "$@" 2>&1 | tee build/fuzz/reports/ctest.log
scripts/fuzz.sh
