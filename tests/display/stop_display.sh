#!/usr/bin/env bash
# Stops the shared X server that start_display.sh started (ctest fixture cleanup).
# Usage: stop_display.sh DIR
dir=$1
if [[ -f $dir/pid ]]; then
  pid=$(cat "$dir/pid")
  kill "$pid" 2>/dev/null
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
fi
rm -f "$dir/display" "$dir/pid"
exit 0
