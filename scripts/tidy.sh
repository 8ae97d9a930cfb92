#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy: bugprone, performance, modernize, naming) over every SeaState
# source file the ci build compiles (core, vis, app; not the tests), two files at a time, from
# that build's compile_commands.json. Writes build/ci/reports/tidy.txt and fails on any finding.
# A unity build's batch (CMakeFiles/.../Unity/unity_N_cxx.cxx) is checked as its sources, each
# with the batch's command; a source compiled in two targets (ModelOptions.cpp: the CLI and the
# Python module) is checked once, with its first command.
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
# The project's own translation units, from the compile database (generated sources excluded),
# written to a database of their own with one command per file.
db=$build/reports/tidy-db
mkdir -p "$db"
mapfile -t files < <(/usr/bin/python3 - "$build/compile_commands.json" "$PWD" "$db" <<'PY'
import json, os, re, sys
root, out = sys.argv[2], sys.argv[3]
entries, seen = [], set()
for entry in json.load(open(sys.argv[1])):
    unity = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
    sources = [unity]
    if re.search(r"/Unity/unity_[0-9]+_cxx\.cxx$", unity):
        sources = re.findall(r'^#include "(.*)"$', open(unity).read(), re.M)
    for path in sources:
        rel = os.path.relpath(path, root)
        if rel.split(os.sep)[0] in ("core", "vis", "app") and rel not in seen:
            seen.add(rel)
            command = entry["command"].replace(unity, path)
            # GCC's flag for unity batches (cmake/SeaStateTarget.cmake), unknown to clang.
            command = command.replace(" -Wno-subobject-linkage", "")
            entries.append(dict(entry, file=path, command=command))
            print(rel)
json.dump(entries, open(os.path.join(out, "compile_commands.json"), "w"), indent=1)
PY
)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
printf '%s\n' "${files[@]}" |
  xargs -P 2 -n 1 clang-tidy -p "$db" --quiet > "$log" 2> /dev/null || true
findings=$(grep -cE '(warning|error): ' "$log" || true)
grep -E '(warning|error): ' "$log" | sort -u > "$report" || true
echo "clang-tidy: ${#files[@]} files, $findings findings" | tee -a "$report"
if [[ $findings -ne 0 ]]; then
  head -40 "$report"
  exit 1
fi
