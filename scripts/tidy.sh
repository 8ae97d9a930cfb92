#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy: bugprone, performance, modernize, naming) over every SeaState
# source file the ci build compiles (core, vis, app; not the tests), two files at a time, from
# that build's compile_commands.json. Writes build/ci/reports/tidy.txt and fails on any finding.
# Usage: scripts/tidy.sh [BUILD_DIR]   (default build/ci; configure it first)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/ci}
report=$build/reports/tidy.txt
mkdir -p "$build/reports"
if [[ ! -f $build/compile_commands.json ]]; then
  echo "tidy: no $build/compile_commands.json (run cmake --preset ci first)" >&2
  exit 1
fi
# The project's own translation units, from the compile database (generated sources excluded).
mapfile -t files < <(/usr/bin/python3 - "$build/compile_commands.json" "$PWD" <<'PY'
import json, os, sys
root = sys.argv[2]
seen = set()
for entry in json.load(open(sys.argv[1])):
    path = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
    rel = os.path.relpath(path, root)
    if rel.split(os.sep)[0] in ("core", "vis", "app") and rel not in seen:
        seen.add(rel)
        print(rel)
PY
)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
printf '%s\n' "${files[@]}" |
  xargs -P 2 -n 1 clang-tidy -p "$build" --quiet > "$log" 2> /dev/null || true
findings=$(grep -cE '(warning|error): ' "$log" || true)
grep -E '(warning|error): ' "$log" | sort -u > "$report" || true
echo "clang-tidy: ${#files[@]} files, $findings findings" | tee -a "$report"
if [[ $findings -ne 0 ]]; then
  head -40 "$report"
  exit 1
fi
