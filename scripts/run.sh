#!/usr/bin/env bash
# Installs what is missing, builds the release preset, then opens the SeaState GUI on the default
# scenario (data/scenarios/moderate-to-rough.json: the wind rises from 8 to 14 m/s at t = 10 s).
# Extra arguments go to seastate-gui (e.g. --scenario FILE); `scripts/run.sh cli ARGS...` runs the
# command line `seastate ARGS...` instead. Without a display ($DISPLAY empty) the GUI runs under
# Xvfb and saves a screenshot, and this script says how to see the real window.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target seastate seastate-gui

if [ "${1:-}" = cli ]; then
  shift
  if [ $# -eq 0 ]; then
    set -- summary
  fi
  exec build/release/bin/seastate "$@"
fi

gui=build/release/bin/seastate-gui
scenario=data/scenarios/moderate-to-rough.json
if [ $# -eq 0 ] && [ -f "$scenario" ]; then
  set -- --scenario "$scenario"
fi

if [ -n "${DISPLAY:-}" ]; then
  exec "$gui" "$@"
fi

shot=build/release/seastate-screenshot.png
echo "run: no display (\$DISPLAY is empty), so the window cannot open here." >&2
echo "run: running the GUI under Xvfb for 15 s and saving a screenshot to $shot ..." >&2
if ! command -v xvfb-run >/dev/null; then
  echo "run: xvfb-run is missing; install xvfb, or run this on a machine with a display" >&2
  exit 1
fi
xvfb-run -a -s "-screen 0 1280x800x24" "$gui" "$@" --screenshot "$shot" --after 15
echo "run: saved $shot (open it with any image viewer)."
echo "run: to use the GUI itself, run scripts/run.sh in a desktop session, or log in with"
echo "     'ssh -X' (or -Y) so that \$DISPLAY is set, and run it again."
