#!/usr/bin/env bash
# Installs what is missing, configures the CI preset (warnings are errors), builds, and runs the
# whole test suite (every ctest label except bench).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci "$@"
