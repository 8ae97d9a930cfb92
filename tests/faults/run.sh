#!/usr/bin/env bash
# Faults during `seastate run` (and, for memory, every command): a full file system, the output folder made read-only mid-run,
# SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGKILL at random frames, an index that must not fall behind
# on tiny fast frames, the stop latency on large slow ones, and a hostile user planting symlinks at
# every name a run uses. After each, the series left must open and list only complete frames
# (check_series.py reads every listed file with VTK), the run's exit status must say what
# happened, and a rerun with --force must succeed and leave no file of the old run behind.
# Usage: run.sh SEASTATE REPORT_FILE [SEASTATE_GUI [SECTION...]]   (runs as root: mounts a small
# tmpfs and a read-only bind). With SECTIONs (numbers) it runs only those, so that ctest can run
# the sections as tests of their own side by side; each section stands alone. The sections are
# not indented inside their `if`, so that their here-documents keep their closing word at the
# line's start.
set -uo pipefail

seastate=$1
report=$2
gui=${3:-} # seastate-gui, for its own edges (section 13); left out when not built
sections=("${@:4}")
wanted() { [[ ${#sections[@]} -eq 0 || " ${sections[*]} " == *" $1 "* ]]; }
here=$(cd "$(dirname "$0")" && pwd)
scenario=$here/fault-scenario.json
check="/usr/bin/python3 $here/check_series.py"
work=$(mktemp -d)
injected=0
survived=0
failures=()
RANDOM=${SEASTATE_FAULT_SEED:-$$}
# A script's background commands start with SIGINT and SIGQUIT ignored, and seastate keeps a
# signal ignored at its start ignored (as under nohup): the runs these faults signal get them back.
background=(env --default-signal=INT,QUIT)

cleanup() {
  for m in $(findmnt -rn -o TARGET | grep -F "$work" | sort -r); do umount "$m" 2>/dev/null; done
  chattr -R -i "$work" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

frames_on_disk() { find "$1" -maxdepth 1 -name 'surface_*.vtp' 2>/dev/null | wc -l; }

listed_frames() { # the frames surface.pvd in $1 lists (0 without an index)
  local n
  n=$(grep -c '<DataSet' "$1/surface.pvd" 2>/dev/null)
  echo "${n:-0}"
}
wait_frames() { # waits until $1 holds $2 frames or the process $3 ends
  while [[ $(frames_on_disk "$1") -lt $2 ]] && kill -0 "$3" 2>/dev/null; do sleep 0.02; done
}

# Checks the folder and reruns with --force (a short run, so the check stays quick).
survives() { # name folder expected-status got-status
  local name=$1 out=$2 expected=$3 got=$4 listed
  if [[ "$got" != "$expected" ]]; then
    failures+=("$name: exit status $got, expected $expected"); return
  fi
  if ! listed=$($check "$out" 2>&1); then
    failures+=("$name: series broken: $listed"); return
  fi
  if ! "$seastate" run --scenario "$scenario" --out "$out" --frames 3 --force > /dev/null 2>&1 ||
     ! $check "$out" 3 > /dev/null 2>&1; then
    failures+=("$name: rerun with --force failed"); return
  fi
  if [[ -n $(find "$out" -name '*.tmp') ]]; then
    failures+=("$name: temporaries left after the rerun: $(find "$out" -name '*.tmp')"); return
  fi
  local left
  left=$(find "$out" -maxdepth 1 \( -name 'surface_*.vtp' -o -name 'components_*.vtp' \) | wc -l)
  if [[ $left -ne 6 ]]; then
    failures+=("$name: $left frame files after a 3-frame rerun (orphans of the old run)"); return
  fi
  survived=$((survived + 1))
  echo "fault $name: survived, $listed complete frames listed"
}

# Frames that take a while (a 256-cell, 4-level grid, every array, zlib): sections 5 and 7.
cat > "$work/large.json" <<'JSON'
{"wind": [{"time": 0, "speed": 10, "direction": 0}], "grid": {"cells": 256, "levels": 4},
 "output": {"fps": 10, "duration": 1000, "compression": "zlib",
            "arrays": ["Displacement", "Height", "HorizontalDisplacement", "Jacobian", "Normals", "RestPosition"]}}
JSON

if wanted 1; then
# 1. A full file system: a 4 MB tmpfs (or, where mounting is not allowed, a 4 MB file-size limit).
injected=$((injected + 1))
mkdir -p "$work/small"
if mount -t tmpfs -o size=4m tmpfs "$work/small" 2>/dev/null; then
  "$seastate" run --scenario "$scenario" --out "$work/small/out" > /dev/null 2> "$work/err"
  got=$?
  grep -q "No space left on device" "$work/err" || failures+=("full-fs: no ENOSPC message: $(cat "$work/err")")
  mount -o remount,size=64m "$work/small"
  survives full-fs "$work/small/out" 1 "$got"
else
  (ulimit -f 4096; "$seastate" run --scenario "$scenario" --out "$work/small/out" > /dev/null 2> "$work/err")
  survives full-fs-rlimit "$work/small/out" 1 $?
fi

fi # section 1

if wanted 2; then
# 2. The folder made read-only mid-run (chmod does not stop root).
injected=$((injected + 1))
out=$work/ro/out
mkdir -p "$out"
"${background[@]}" "$seastate" run --scenario "$scenario" --out "$out" --force > /dev/null 2> "$work/err" &
pid=$!
wait_frames "$out" $((3 + RANDOM % 6)) "$pid"
# The immutable attribute stops root too (no entry can be created or renamed in the folder); where
# the file system has none, a read-only bind mount over the folder.
if chattr +i "$out" 2>/dev/null; then
  how=immutable
else
  how=bind
  mount --bind "$out" "$out" && mount -o remount,bind,ro "$out"
fi
wait "$pid"
got=$?
if [[ $how == immutable ]]; then chattr -i "$out"; else umount "$out"; fi
survives "read-only ($how)" "$out" 1 "$got"

fi # section 2

if wanted 3; then
# 3. Signals at random frames: SIGINT and SIGTERM stop cleanly (128 + signal), SIGKILL leaves what
# the atomic renames left.
for signal in INT TERM KILL HUP QUIT KILL; do
  injected=$((injected + 1))
  out=$work/sig-$injected
  "${background[@]}" "$seastate" run --scenario "$scenario" --out "$out" > /dev/null 2> "$work/err" &
  pid=$!
  wait_frames "$out" $((1 + RANDOM % 20)) "$pid"
  sleep "0.0$((RANDOM % 10))"
  kill -s "$signal" "$pid"
  wait "$pid" 2>/dev/null
  got=$?
  survives "SIG$signal" "$out" $((128 + $(kill -l "$signal"))) "$got"
done

fi # section 3

if wanted 4; then
# 4. The index keeps up: tiny lz4 frames written as fast as the disk allows. Sampled for 2 s, the
# frame files on disk never run more than 4 ahead of surface.pvd (2 waiting for their fsync, 2 in
# the hands of the writer threads); a SIGKILL then leaves at most 4 unlisted frames.
injected=$((injected + 1))
out=$work/lag
cat > "$work/tiny.json" <<'JSON'
{"wind": [{"time": 0, "speed": 10, "direction": 0}], "grid": {"cells": 8, "levels": 1}, "output": {"fps": 100, "duration": 10000, "compression": "lz4"}}
JSON
sync # the earlier faults' dirty pages would make the first fsyncs take seconds
"${background[@]}" "$seastate" run --scenario "$work/tiny.json" --out "$out" > /dev/null 2>&1 &
pid=$!
worst=0
# 2 s, or up to 30 s while fewer than 20 frames are listed (a loaded disk can take seconds per
# fsync).
end=$((SECONDS + 2))
while { [[ $SECONDS -lt $end ]] || { [[ $SECONDS -lt $((end + 28)) ]] &&
        [[ $(listed_frames "$out") -lt 20 ]]; }; } &&
      kill -0 "$pid" 2>/dev/null; do
  # Files first, then the index: the index read can only be newer than the listing.
  on_disk=$(frames_on_disk "$out")
  listed=$(listed_frames "$out")
  [[ $((on_disk - listed)) -gt $worst ]] && worst=$((on_disk - listed))
  sleep 0.05
done
kill -KILL "$pid"; wait "$pid" 2>/dev/null
listed=$(listed_frames "$out")
unlisted=$(($(frames_on_disk "$out") - listed))
echo "fault index-lag: $listed frames listed, index at most $worst behind, $unlisted unlisted after SIGKILL"
if [[ $worst -gt 4 || $unlisted -gt 4 || $listed -lt 1 ]]; then
  failures+=("index-lag: index $worst behind, $unlisted unlisted after SIGKILL, $listed listed")
else
  survives index-lag "$out" 137 137
fi

fi # section 4

if wanted 5; then
# 5. Stop latency: frames that take a while (a 256-cell, 4-level grid, every array, zlib). SIGINT
# and SIGQUIT must end the run within 1 s plus the time of one frame (measured as a 1-frame run).
start=$(date +%s%N)
"$seastate" run --scenario "$work/large.json" --out "$work/one" --frames 1 > /dev/null 2>&1
frame_ms=$((($(date +%s%N) - start) / 1000000))
for signal in INT QUIT; do
  injected=$((injected + 1))
  out=$work/latency-$signal
  "${background[@]}" "$seastate" run --scenario "$work/large.json" --out "$out" > /dev/null 2>&1 &
  pid=$!
  wait_frames "$out" 2 "$pid"
  sleep "0.$((RANDOM % 10))"
  sent=$(date +%s%N)
  kill -s "$signal" "$pid"
  wait "$pid" 2>/dev/null
  got=$?
  latency_ms=$((($(date +%s%N) - sent) / 1000000))
  echo "fault latency-SIG$signal: stopped $latency_ms ms after the signal (bound 1000 + $frame_ms ms)"
  if [[ $latency_ms -gt $((1000 + frame_ms)) ]]; then
    failures+=("latency-SIG$signal: $latency_ms ms after the signal, bound $((1000 + frame_ms)) ms")
  else
    survives "latency-SIG$signal" "$out" $((128 + $(kill -l "$signal"))) "$got"
  fi
done

fi # section 5

if wanted 6; then
# 6. A hostile user who can write to the output folder keeps planting symlinks to a root-only file
# at every name a run uses (and swaps any temporary it sees for one). The file must stay as it was;
# the run may fail (exit 1) but never writes through a link, crashes or hangs.
injected=$((injected + 1))
attack=$(mktemp -d)
chmod 755 "$attack"
out=$attack/out
mkdir "$out"
chown nobody:nogroup "$out"
secret=$work/secret
printf 'root only\n' > "$secret"
chmod 600 "$secret"
before=$(md5sum < "$secret")
names="surface.pvd components.pvd spectrum.csv components.csv"
for i in $(seq -f '%06g' 0 40); do names="$names surface_$i.vtp components_$i.vtp"; done
# A run still going after 120 s counts as hung: timeout kills it (exit 137).
"${background[@]}" timeout --signal=KILL 120 "$seastate" run --scenario "$scenario" --out "$out" \
  --frames 30 > /dev/null 2> "$work/err" &
pid=$!
wait_frames "$out" 1 "$pid" # the folder is open: from now on every name is contested
setpriv --reuid=nobody --regid=nogroup --clear-groups bash -c '
  out=$1; secret=$2; shift 2
  for ((round = 0; round < 2000; ++round)); do
    for n in "$@"; do ln -sn "$secret" "$out/$n" 2>/dev/null; ln -sfn "$secret" "$out/$n.tmp" 2>/dev/null; done
    for t in "$out"/*.tmp; do [[ -L $t ]] || { rm -f "$t"; ln -sfn "$secret" "$t"; } 2>/dev/null; done
  done' attacker "$out" "$secret" $names &
attacker=$!
wait "$pid"
got=$?
kill "$attacker" 2>/dev/null; wait "$attacker" 2>/dev/null
after=$(md5sum < "$secret")
echo "fault symlink-attack: run exit status $got, $(find "$out" -maxdepth 1 -type l | wc -l) planted links left untouched"
if [[ "$before" != "$after" || $(stat -c %s "$secret") -ne 10 ]]; then
  failures+=("symlink-attack: the root-only file was written through a planted link")
elif [[ $got -ne 0 && $got -ne 1 && $got -ne 2 ]]; then
  failures+=("symlink-attack: exit status $got: $(head -c 300 "$work/err")")
else
  survived=$((survived + 1))
fi
rm -rf "$attack"

fi # section 6

if wanted 7; then
# 7. Out of memory: address-space limits (KiB) from too small to start, through the ones a run is
# refused under (VTK's compressor once died at 180 to 225 MB), to just above what it is asked for.
# Each run must end with exit 1 and one line saying so (or succeed), never abort, and leave a valid
# series without temporaries; the run under the highest limit must succeed.
for limit in 100000 150000 180000 190000 200000 205000 210000 215000 220000 225000 245000 260000; do
  injected=$((injected + 1))
  out=$work/oom-$limit
  (ulimit -v "$limit"; exec "$seastate" run --scenario "$work/large.json" --out "$out" --frames 3 \
    > /dev/null 2> "$work/err")
  got=$?
  echo "fault oom-$limit: exit status $got: $(head -c 200 "$work/err")"
  if [[ $got -ne 0 && $got -ne 1 ]]; then
    failures+=("oom-$limit: exit status $got: $(head -c 300 "$work/err")")
  elif [[ $limit -eq 260000 && $got -ne 0 ]]; then
    failures+=("oom-$limit: a run that was asked for less address space failed: $(head -c 300 "$work/err")")
  elif [[ $got -eq 1 && ( $(wc -l < "$work/err") -ne 1 || -z $(grep -i "memory\|Cannot allocate\|Resource temporarily" "$work/err") ) ]]; then
    failures+=("oom-$limit: not one line about memory: $(head -c 300 "$work/err")")
  elif [[ -d $out && -n $(find "$out" -name '*.tmp') ]]; then
    failures+=("oom-$limit: temporaries left: $(find "$out" -name '*.tmp')")
  elif [[ -d $out ]] && ! $check "$out" > /dev/null 2>&1; then
    failures+=("oom-$limit: series broken: $($check "$out" 2>&1)")
  else
    survived=$((survived + 1))
  fi
done

fi # section 7

if wanted 9; then
# 9. A stop during the catch-up to a late --from (1.8e7 model steps, several seconds, before the
# first frame): SIGINT and SIGTERM must end it within 1 s, with a valid empty series.
for signal in INT TERM; do
  injected=$((injected + 1))
  out=$work/catch-up-$signal
  "${background[@]}" "$seastate" run --scenario "$scenario" --out "$out" --from 900000 --frames 2 > /dev/null 2>&1 &
  pid=$!
  while [[ ! -e $out/surface.pvd ]] && kill -0 "$pid" 2>/dev/null; do sleep 0.02; done
  sleep 0.3
  sent=$(date +%s%N)
  kill -s "$signal" "$pid"
  wait "$pid" 2>/dev/null
  got=$?
  latency_ms=$((($(date +%s%N) - sent) / 1000000))
  echo "fault catch-up-SIG$signal: stopped $latency_ms ms after the signal (bound 1000 ms)"
  if [[ $latency_ms -gt 1000 ]]; then
    failures+=("catch-up-SIG$signal: $latency_ms ms after the signal, bound 1000 ms")
  else
    survives "catch-up-SIG$signal" "$out" $((128 + $(kill -l "$signal"))) "$got"
  fi
done

fi # section 9

if wanted 10; then
# 10. A run started under nohup goes on after SIGHUP (a signal ignored at the start stays
# ignored), and still stops on SIGINT.
injected=$((injected + 1))
out=$work/nohup
nohup "${background[@]}" "$seastate" run --scenario "$scenario" --out "$out" > /dev/null 2> "$work/err" &
pid=$!
wait_frames "$out" 3 "$pid"
kill -HUP "$pid"
sleep 0.5
if ! kill -0 "$pid" 2>/dev/null; then
  wait "$pid"
  failures+=("nohup: the run ended on SIGHUP (exit status $?): $(head -c 200 "$work/err")")
else
  before=$(frames_on_disk "$out")
  wait_frames "$out" $((before + 2)) "$pid"
  kill -INT "$pid"
  wait "$pid"
  got=$?
  echo "fault nohup: went on after SIGHUP ($before, then $(frames_on_disk "$out") frames), exit status $got after SIGINT"
  survives nohup "$out" 130 "$got"
fi

fi # section 10

if wanted 11; then
# 11. --force replaces only the names the series itself uses: files named almost like frames
# (other digit counts, other piece numbers) are somebody else's and stay as they were.
injected=$((injected + 1))
out=$work/foreign
mkdir -p "$out"
"$seastate" run --scenario "$scenario" --out "$out" --frames 4 > /dev/null 2>&1
foreign="surface_1.vtp components_2023.vtp surface_12.pvtp surface_00000.vtp surface_0000000.vtp
         surface_000001_01.vtp surface.pvd.bak components_000001.vtp.old spectrum.csv.tmp.x"
for name in $foreign; do printf 'not SeaState %s\n' "$name" > "$out/$name"; done
"$seastate" run --scenario "$scenario" --out "$out" --frames 2 --force > /dev/null 2> "$work/err"
got=$?
lost=""
for name in $foreign; do
  [[ $(cat "$out/$name" 2>/dev/null) == "not SeaState $name" ]] || lost="$lost $name"
done
left=$(find "$out" -maxdepth 1 \( -name 'surface_??????.vtp' -o -name 'components_??????.vtp' \) | wc -l)
echo "fault force-foreign: exit status $got, foreign files lost:${lost:- none}, $left frame files"
if [[ $got -ne 0 || -n $lost || $left -ne 4 ]]; then
  failures+=("force-foreign: exit status $got, removed or changed:${lost:- none}, $left frame files (expected 4): $(head -c 200 "$work/err")")
else
  survived=$((survived + 1))
fi

fi # section 11

if wanted 12; then
# 12. The cost of a frame does not grow with the series (the index once was rewritten whole at
# every frame: CPU time grew as frames^2). Tiny frames on a tmpfs (no disk waits), 500 and 4000 of
# them: 8 times the frames must cost at most 11 times the CPU time (linear is 8, plus start-up;
# the rewritten index took 14 to 15 times).
injected=$((injected + 1))
mkdir -p "$work/cpu"
mount -t tmpfs -o size=512m tmpfs "$work/cpu" 2>/dev/null
cat > "$work/cpu.json" <<'JSON'
{"wind": [{"time": 0, "speed": 10, "direction": 0}], "grid": {"cells": 8, "levels": 1}, "output": {"fps": 100, "duration": 10000, "compression": "lz4"}}
JSON
cpu_of() { # CPU seconds (user + system) of a run of $1 tiny frames
  /usr/bin/time -f "%U %S" -o "$work/cpu-time" "$seastate" run --scenario "$work/cpu.json" \
    --out "$work/cpu/out-$1" --frames "$1" > /dev/null 2>&1
  awk '{ printf "%.2f", $1 + $2 }' "$work/cpu-time"
  rm -rf "$work/cpu/out-$1"
}
cpu_small=$(cpu_of 500)
cpu_large=$(cpu_of 4000)
ratio=$(awk -v a="$cpu_small" -v b="$cpu_large" 'BEGIN { printf "%.1f", (a > 0 ? b / a : 99) }')
echo "fault cpu-per-frame: 500 frames $cpu_small s, 4000 frames $cpu_large s of CPU (x$ratio for x8 frames)"
if awk -v r="$ratio" 'BEGIN { exit !(r > 11) }'; then
  failures+=("cpu-per-frame: 8 times the frames took $ratio times the CPU time ($cpu_small s, $cpu_large s)")
else
  survived=$((survived + 1))
fi
umount "$work/cpu" 2>/dev/null

fi # section 12

if wanted 13; then
# 13. seastate-gui's edges, without a display: its help written to a full device is a failure
# (exit 1), a display that does not answer is a message and exit 1 (Qt's xcb platform aborts), a
# stray word on its command line is bad input (exit 2). Each with one line on stderr.
if [[ -n $gui ]]; then
  gui_case() { # name expected-status expected-text stdout command...
    local name=$1 expected=$2 text=$3 stdout=$4 got
    shift 4
    injected=$((injected + 1))
    timeout 30 "$@" > "$stdout" 2> "$work/err"
    got=$?
    echo "fault gui-$name: exit status $got: $(head -c 150 "$work/err")"
    if [[ $got -ne $expected || $(wc -l < "$work/err") -ne 1 ]] || ! grep -qF -- "$text" "$work/err"; then
      failures+=("gui-$name: exit status $got (expected $expected), stderr: $(head -c 300 "$work/err")")
    else
      survived=$((survived + 1))
    fi
  }
  gui_case help-full 1 "cannot write standard output" /dev/full "$gui" --help
  gui_case version-full 1 "cannot write standard output" /dev/full "$gui" --version
  gui_case no-x-server 1 "cannot open the display" /dev/null env DISPLAY=:999 QT_QPA_PLATFORM= "$gui"
  gui_case stray-argument 2 'unexpected argument "bad.json"' /dev/null \
    env -u DISPLAY "$gui" bad.json --screenshot "$work/s.png"
fi

fi # section 13

if wanted 14; then
# 14. Names in output are escaped: a measured file or a record whose name holds a newline is
# printed on one line, as "...\n...".
injected=$((injected + 1))
named=$work/$'sp\nec.data_spec'
cp "$here/../../data/ndbc/41010.data_spec" "$named"
"$seastate" summary --spectrum-file "$named" > "$work/out" 2> "$work/err"
got=$?
source_line=$(grep -F "source" "$work/out")
echo "fault name-in-output: exit status $got, $source_line"
if [[ $got -ne 0 || $(grep -c "ec.data_spec" "$work/out") -ne 1 || $source_line != *'sp\nec.data_spec'* ]]; then
  failures+=("name-in-output: exit status $got, the name not escaped on one line: $(head -c 300 "$work/out")")
else
  survived=$((survived + 1))
fi

fi # section 14

if wanted 8; then
# 8. Out of memory outside `run`: every command under address-space limits from too small to start
# to enough, on outputs and inputs of tens of MB (JSON documents, a scenario at the value cap, a
# long record). Each must exit 0, 1 with one line about memory, or 2 (bad input) with one line;
# never abort (nlohmann's json allocates in its destructor: a document dropped while a bad_alloc
# unwinds once ended the program).
ndbc=$here/../../data/ndbc
/usr/bin/python3 - "$work" <<'PY'
import json, random, sys
work = sys.argv[1]
json.dump({"wind": [{"time": 0, "speed": 20, "direction": 0}], "spreading": {"directions": 1024},
           "output": {"duration": 0.2}}, open(work + "/oom-transition.json", "w"))
json.dump({"wind": [{"time": i * 0.001, "speed": 10, "direction": 0} for i in range(49000)],
           "output": {"duration": 0.1}}, open(work + "/oom-schedule.json", "w"))
random.seed(1)
with open(work + "/oom-record.csv", "w") as f:
    f.write("t,eta\n")
    for i in range(300000):
        f.write("%.1f,%.6f\n" % (i * 0.5, random.gauss(0, 1)))
PY
oom_commands=(
  "summary --directions 1024"
  "components --directions 1024 --format json"
  "components --directions 1024 --format csv"
  "components --spectrum-file $ndbc/41010w2019part.txt.gz --directions 1024 --format json"
  "summary --spectrum-file $ndbc/41010w2019part.txt.gz --directions 1024"
  "spectrum --samples 1000000 --format json"
  "spectrum --samples 1000000 --format csv"
  "transition --scenario $work/oom-transition.json --format json"
  "transition --scenario $work/oom-schedule.json --totals --format json"
  "probe --directions 1024 --duration 20"
  "stats $work/oom-record.csv --format json"
)
for command in "${oom_commands[@]}"; do
  injected=$((injected + 1))
  bad=""
  statuses=""
  # The smallest limit is just above what the loader needs to map the program and its shared
  # libraries (about 85 MB with FFTW; below it the loader fails before SeaState runs).
  for limit in 90000 100000 110000 130000 160000 200000 300000; do
    # shellcheck disable=SC2086 # the command's words
    (ulimit -v "$limit"; exec "$seastate" $command > /dev/null 2> "$work/err")
    got=$?
    statuses="$statuses $limit:$got"
    lines=$(wc -l < "$work/err")
    if [[ $got -ne 0 && $got -ne 1 && $got -ne 2 ]]; then
      bad="under ulimit -v $limit exit status $got: $(head -c 200 "$work/err" | tr '\n' ' ')"
    elif [[ $got -ne 0 && $lines -ne 1 ]]; then
      bad="under ulimit -v $limit exit status $got with $lines lines: $(head -c 200 "$work/err" | tr '\n' ' ')"
    elif [[ $got -eq 1 ]] && ! grep -qi "memory" "$work/err"; then
      bad="under ulimit -v $limit exit 1 not about memory: $(head -c 200 "$work/err")"
    fi
    [[ -n $bad ]] && break
  done
  name="oom-${command%% *}"
  echo "fault $name (${command:0:60}): exit statuses$statuses"
  if [[ -n $bad ]]; then
    failures+=("$name ($command): $bad")
  else
    survived=$((survived + 1))
  fi
done
fi # section 8

for f in "${failures[@]}"; do
  echo "FAIL $f"
done
mkdir -p "$(dirname "$report")"
echo "faults: $injected injected, $survived survived" | tee "$report"
[[ $survived -eq $injected ]]
