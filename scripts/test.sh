#!/usr/bin/env bash
# Installs what is missing, then builds and runs the whole test suite: the CI preset (release,
# warnings are errors; every ctest label except bench, including the bad-input battery, the
# faults during `seastate run` and the soak tests), then the sanitizer preset (clang with
# AddressSanitizer + UndefinedBehaviorSanitizer: the core, vis and cli tests and the fuzz corpora
# replayed, any report fails; then each libFuzzer target for SEASTATE_FUZZ_SECONDS, default 60),
# and clang-tidy over the sources the ci build compiles (scripts/tidy.sh; any finding fails).
# ctest runs two tests at a time (the presets' jobs); arguments go to both ctest runs. Ends with a
# summary of what was tried (scripts/summary.sh), also when a stage failed.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
rm -rf build/ci/reports build/asan/reports
trap 'scripts/summary.sh' EXIT

mkdir -p build/ci/reports build/asan/reports
cmake --preset ci
cmake --build --preset ci
ctest --preset ci "$@" 2>&1 | tee build/ci/reports/ctest.log

cmake --preset asan
cmake --build --preset asan
ctest --preset asan "$@" 2>&1 | tee build/asan/reports/ctest.log
scripts/fuzz.sh

# Last, so that a finding does not hide a test's result: clang-tidy over core, vis and app.
scripts/tidy.sh build/ci
