#!/usr/bin/env bash
# Runs a command on the suite's shared X server (start_display.sh): DISPLAY from DIR/display.
# Usage: with_display.sh DIR COMMAND [ARGS...]
dir=$1
shift
if [[ ! -s $dir/display ]]; then
  echo "with_display: no shared X server in $dir (run ctest, whose fixture starts it)" >&2
  exit 1
fi
DISPLAY=":$(tr -d '\n' < "$dir/display")" exec "$@"
