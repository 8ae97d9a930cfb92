#!/usr/bin/env bash
# Starts the X server that the suite's GUI and render tests share (ctest fixture "display"): one
# Xvfb for the whole run instead of one xvfb-run per test, which cost about 1.7 s each before the
# test's own first line. Xvfb picks a free display number itself (-displayfd), so several build
# trees, or a developer's own xvfb-run, can run beside it. The number goes to DIR/display, the
# server's pid to DIR/pid; tests reach it through with_display.sh.
# Usage: start_display.sh DIR [SCREEN]   (SCREEN defaults to 1280x800x24)
set -euo pipefail
dir=$1
screen=${2:-1280x800x24}
mkdir -p "$dir"
if [[ -f $dir/pid ]] && kill -0 "$(cat "$dir/pid")" 2>/dev/null; then
  kill "$(cat "$dir/pid")" 2>/dev/null || true
fi
rm -f "$dir/display" "$dir/pid"
# setsid and no inherited output: ctest waits for every holder of the test's pipes to exit.
setsid Xvfb -displayfd 3 -screen 0 "$screen" -nolisten tcp -noreset 3> "$dir/display" \
  > "$dir/xvfb.log" 2>&1 < /dev/null &
echo $! > "$dir/pid"
for _ in $(seq 200); do
  if [[ -s $dir/display ]]; then
    echo "Xvfb :$(tr -d '\n' < "$dir/display") (pid $(cat "$dir/pid"), screen $screen)"
    exit 0
  fi
  kill -0 "$(cat "$dir/pid")" 2>/dev/null || break
  sleep 0.05
done
echo "start_display: Xvfb did not start: $(tail -c 500 "$dir/xvfb.log")" >&2
exit 1
