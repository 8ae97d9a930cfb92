#!/usr/bin/env bash
# Faults during `seastate run`: a full file system, the output folder made read-only mid-run, and
# SIGINT, SIGTERM and SIGKILL at random frames. After each, the series left must open and list
# only complete frames (check_series.py reads every listed file with VTK), the run's exit status
# must say what happened, and a rerun with --force must succeed.
# Usage: run.sh SEASTATE REPORT_FILE   (runs as root: mounts a small tmpfs and a read-only bind)
set -uo pipefail

seastate=$1
report=$2
here=$(cd "$(dirname "$0")" && pwd)
scenario=$here/fault-scenario.json
check="/usr/bin/python3 $here/check_series.py"
work=$(mktemp -d)
injected=0
survived=0
failures=()
RANDOM=${SEASTATE_FAULT_SEED:-$$}

cleanup() {
  for m in $(findmnt -rn -o TARGET | grep -F "$work" | sort -r); do umount "$m" 2>/dev/null; done
  chattr -R -i "$work" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

frames_on_disk() { find "$1" -maxdepth 1 -name 'surface_*.vtp' 2>/dev/null | wc -l; }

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
  survived=$((survived + 1))
  echo "fault $name: survived, $listed complete frames listed"
}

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

# 2. The folder made read-only mid-run (chmod does not stop root).
injected=$((injected + 1))
out=$work/ro/out
mkdir -p "$out"
"$seastate" run --scenario "$scenario" --out "$out" --force > /dev/null 2> "$work/err" &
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

# 3. Signals at random frames: SIGINT and SIGTERM stop cleanly (128 + signal), SIGKILL leaves what
# the atomic renames left.
for signal in INT TERM KILL INT TERM KILL; do
  injected=$((injected + 1))
  out=$work/sig-$injected
  "$seastate" run --scenario "$scenario" --out "$out" > /dev/null 2> "$work/err" &
  pid=$!
  wait_frames "$out" $((1 + RANDOM % 20)) "$pid"
  sleep "0.0$((RANDOM % 10))"
  kill -s "$signal" "$pid"
  wait "$pid" 2>/dev/null
  got=$?
  survives "SIG$signal" "$out" $((128 + $(kill -l "$signal"))) "$got"
done

for f in "${failures[@]}"; do
  echo "FAIL $f"
done
mkdir -p "$(dirname "$report")"
echo "faults: $injected injected, $survived survived" | tee "$report"
[[ $survived -eq $injected ]]
