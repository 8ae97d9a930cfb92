#!/usr/bin/env bash
# Installs what is missing, configures and builds the release preset, then runs SeaState
# (extra arguments go to `seastate`; without any it prints the sea state of the default wind).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
if [ $# -eq 0 ]; then
  set -- summary
fi
exec build/release/app/seastate "$@"
