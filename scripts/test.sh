#!/usr/bin/env bash
# Installs what is missing, then builds and runs the whole test suite twice: the CI preset
# (release, warnings are errors; every ctest label except bench) and the sanitizer preset
# (AddressSanitizer + UndefinedBehaviorSanitizer on the core, vis and cli tests; any report fails).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh

cmake --preset ci
cmake --build --preset ci
ctest --preset ci "$@"

cmake --preset asan
cmake --build --preset asan
ctest --preset asan "$@"
