#!/usr/bin/env bash
# seastate-gui's first look from the command line: --help and --version work without a display, a
# start without one says what to do (exit 1, not Qt's abort), and the first window fits a small
# screen (1024x700 under Xvfb, no window manager) whatever the flags.
# Usage: first_window.sh SEASTATE_GUI
set -uo pipefail
gui=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$gui" --help > "$work/help" 2>&1
[[ $? -eq 0 && $(grep -c -- "--scenario" "$work/help") -ge 1 ]] || fail "--help without a display: $(head -c 200 "$work/help")"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$gui" --version > "$work/version" 2>&1
[[ $? -eq 0 && $(cat "$work/version") == "seastate-gui "* ]] || fail "--version without a display: $(cat "$work/version")"
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$gui" > "$work/none" 2>&1
got=$?
[[ $got -eq 1 && $(grep -c "xvfb-run" "$work/none") -eq 1 ]] || fail "no display: exit $got: $(head -c 200 "$work/none")"

xvfb-run -a -s "-screen 0 1024x700x24" "$gui" --screenshot "$work/first.png" --after 1 > /dev/null 2>&1
size=$(/usr/bin/python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print('%dx%d' % struct.unpack('>II', d[16:24]))" "$work/first.png" 2>/dev/null)
[[ $size == "1024x700" ]] || fail "first window on a 1024x700 screen is ${size:-not drawn}"

# No window is wider or taller than asked, whatever its docks hold, nor than its screen.
xvfb-run -a -s "-screen 0 1920x1080x24" "$gui" --size 1024x700 --gauge 0,0 --gauge 20,0 --gauge 40,10 --screenshot "$work/gauges.png" --after 1 > /dev/null 2>&1
size=$(/usr/bin/python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print('%dx%d' % struct.unpack('>II', d[16:24]))" "$work/gauges.png" 2>/dev/null)
[[ $size == "1024x700" ]] || fail "--size 1024x700 with three gauges gives a window of ${size:-nothing}"
xvfb-run -a -s "-screen 0 1024x700x24" "$gui" --size 1280x800 --gauge 0,0 --gauge 20,0 --gauge 40,10 --screenshot "$work/screen.png" --after 1 > /dev/null 2>&1
size=$(/usr/bin/python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print('%dx%d' % struct.unpack('>II', d[16:24]))" "$work/screen.png" 2>/dev/null)
width=${size%x*}
[[ -n $size && $width -le 1024 ]] || fail "--size 1280x800 with three gauges on a 1024x700 screen gives a window of ${size:-nothing}"

xvfb-run -a -s "-screen 0 1024x700x24" "$gui" --tab nowhere > "$work/tab" 2>&1
got=$?
[[ $got -eq 2 && $(grep -c -- "--tab must be charts or directions" "$work/tab") -eq 1 ]] || fail "--tab nowhere: exit $got: $(head -c 200 "$work/tab")"
xvfb-run -a -s "-screen 0 1024x700x24" "$gui" --tab directions --screenshot "$work/tab.png" --after 1 > /dev/null 2>&1
[[ -s "$work/tab.png" ]] || fail "--tab directions --screenshot wrote no picture"

for bad in "a,b" "1" "1e300,0"; do
  xvfb-run -a -s "-screen 0 1024x700x24" "$gui" --gauge "$bad" > "$work/gauge" 2>&1
  got=$?
  [[ $got -eq 2 && $(grep -c -- "--gauge" "$work/gauge") -ge 1 ]] || fail "--gauge $bad: exit $got: $(head -c 200 "$work/gauge")"
done

# A scripted run ignores the saved settings: a Shaded field left by an interactive session does
# not change a screenshot (coloured by height, its reds show), and the settings file is untouched.
mkdir -p "$work/config/SeaState"
printf '[view]\nfield=shaded\ncolormap=viridis\n' > "$work/config/SeaState/seastate-gui.conf"
cp "$work/config/SeaState/seastate-gui.conf" "$work/saved.conf"
XDG_CONFIG_HOME="$work/config" xvfb-run -a -s "-screen 0 1024x700x24" "$gui" --screenshot "$work/scripted.png" --after 1 > /dev/null 2>&1
reds=$(/usr/bin/python3 -c "
import sys, vtk
r = vtk.vtkPNGReader(); r.SetFileName(sys.argv[1]); r.Update()
from vtk.util.numpy_support import vtk_to_numpy
a = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(int)
print(int(((a[:, 0] > 150) & (a[:, 1] < 90) & (a[:, 2] < 90)).sum()))" "$work/scripted.png" 2>/dev/null)
[[ -n $reds && $reds -gt 100 ]] || fail "a scripted screenshot followed the saved Shaded field (${reds:-no} red pixels)"
cmp -s "$work/config/SeaState/seastate-gui.conf" "$work/saved.conf" || fail "a scripted run changed the saved settings"

echo "first window: $failures failures"
exit $((failures > 0))
