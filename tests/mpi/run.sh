#!/usr/bin/env bash
# `mpirun -np 2 seastate run` against serial runs (docs/export.md, "Parallel runs with MPI").
# Usage: run.sh CASE SEASTATE MPIEXEC
#   identical  2 ranks write every file of a serial run byte for byte (several option sets)
#   failing    a rank that cannot write (file-size limit) ends every rank: status 1, one message,
#              a valid series, no temporary
#   badinput   bad input on one rank only ends every rank with status 2; nothing is written
#   signal     SIGTERM to one rank stops both: status 143, a valid series, no orphan frame
#   singleton  without mpirun, and with one rank, the run is a serial one
#   tiled      --split space writes one .pvtp per frame whose pieces read back as the serial grid
#   idle       a rank that waits (rank 1 for its frame turn while rank 0 is held, rank 0 for
#              rank 1's frame while rank 1 is held) uses under 5 % of a core meanwhile
set -uo pipefail

case_name=$1
seastate=$2
mpiexec=$3
here=$(cd "$(dirname "$0")" && pwd)
scenario=$here/mpi-scenario.json
check_series="/usr/bin/python3 $here/../faults/check_series.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Root may start ranks only when told so; two ranks may share the machine's cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun=("$mpiexec" --oversubscribe)

fail() { echo "FAIL: $*" >&2; exit 1; }

same_files() { # every file of folder $1 equals the file of that name in $2, and no more
  local a=$1 b=$2 n=0
  for f in "$a"/*; do
    cmp -s "$f" "$b/$(basename "$f")" || fail "$(basename "$f") differs between $a and $b"
    n=$((n + 1))
  done
  [[ $n -eq $(find "$b" -maxdepth 1 -type f | wc -l) ]] || fail "$b holds other files than $a"
  echo "$n files identical"
}

no_temporaries() {
  [[ -z $(find "$1" -name '*.tmp') ]] || fail "temporaries left in $1: $(find "$1" -name '*.tmp')"
}

unlisted_frames() { # frame files in $1 that surface.pvd / components.pvd do not list
  local f
  for f in "$1"/surface_*.vtp "$1"/components_*.vtp; do
    [[ -e $f ]] || continue
    grep -q "file=\"$(basename "$f")\"" "$1"/*.pvd || echo "$(basename "$f")"
  done
}

case $case_name in
identical)
  for options in "" "--compression lz4 --arrays all" "--from 0.35 --every 3" "--fixed-grid --threads 1" \
                 "--frames 1"; do
    rm -rf "$work/serial" "$work/mpi"
    # shellcheck disable=SC2086
    "$seastate" run --scenario "$scenario" --out "$work/serial" $options > /dev/null ||
      fail "serial run with '$options'"
    # shellcheck disable=SC2086
    "${mpirun[@]}" -np 2 "$seastate" run --scenario "$scenario" --out "$work/mpi" $options \
      > "$work/out.txt" || fail "2 ranks with '$options': $(cat "$work/out.txt")"
    grep -q "^seastate run: " "$work/out.txt" || fail "no summary line"
    [[ $(grep -c "^seastate run: " "$work/out.txt") -eq 1 ]] || fail "more than one summary line"
    echo -n "'$options': "
    same_files "$work/serial" "$work/mpi"
  done
  ;;
failing)
  # Rank 1 may not write files above 500 KiB (bash's ulimit -f counts KiB); an uncompressed
  # surface of 128 cells is about 1.6 MB. Shared memory between ranks is file-backed (and so
  # limited too), so the ranks talk over loopback TCP here.
  args=(run --scenario "$scenario" --out "$work/out" --cells 128 --levels 1 --compression none)
  start=$(date +%s)
  "${mpirun[@]}" --mca btl self,tcp -np 1 "$seastate" "${args[@]}" : \
    -np 1 bash -c 'ulimit -f 500; exec "$0" "$@"' "$seastate" "${args[@]}" \
    > "$work/out.txt" 2> "$work/err.txt"
  status=$?
  [[ $status -eq 1 ]] || fail "status $status, expected 1: $(cat "$work/err.txt")"
  [[ $(($(date +%s) - start)) -lt 60 ]] || fail "took more than 60 s"
  grep -q "seastate: error: cannot write .*surface_000001.vtp.*: File too large" "$work/err.txt" ||
    fail "no message naming the file: $(cat "$work/err.txt")"
  [[ $(grep -c "^seastate: error" "$work/err.txt") -eq 1 ]] || fail "not one message"
  frames=$($check_series "$work/out") || fail "series broken: $frames"
  [[ $frames -eq 1 ]] || fail "$frames frames listed, expected frame 0 only"
  no_temporaries "$work/out"
  [[ -z $(unlisted_frames "$work/out") ]] || fail "unlisted frames: $(unlisted_frames "$work/out")"
  [[ -f $work/out/spectrum.csv && -f $work/out/components.csv ]] || fail "tables not renamed"
  echo "rank 1's write error ended both ranks with status 1 after $frames frame"
  ;;
badinput)
  "${mpirun[@]}" -np 1 "$seastate" run --scenario "$scenario" --out "$work/out" : \
    -np 1 "$seastate" run --scenario "$work/missing.json" --out "$work/out" \
    > /dev/null 2> "$work/err.txt"
  status=$?
  [[ $status -eq 2 ]] || fail "status $status, expected 2: $(cat "$work/err.txt")"
  grep -q "missing.json" "$work/err.txt" || fail "no message naming the file"
  [[ $(grep -c "^seastate: " "$work/err.txt") -eq 1 ]] || fail "not one message"
  [[ ! -e $work/out ]] || fail "the folder was created"
  "${mpirun[@]}" -np 2 "$seastate" run --scenario "$scenario" --out "$work/out" --cells 7 \
    > /dev/null 2> "$work/err.txt"
  status=$?
  [[ $status -eq 2 ]] || fail "--cells 7: status $status"
  [[ $(grep -c "^seastate: --cells" "$work/err.txt") -eq 1 ]] || fail "--cells 7: not one message"
  [[ ! -e $work/out ]] || fail "the folder was created"
  # A refusal known before MPI starts (--dry-run under mpirun) is printed once, by rank 0.
  "${mpirun[@]}" -np 2 "$seastate" run --scenario "$scenario" --out "$work/out" --dry-run \
    > /dev/null 2> "$work/err.txt"
  status=$?
  [[ $status -eq 2 ]] || fail "--dry-run: status $status"
  [[ $(grep -c "^seastate: " "$work/err.txt") -eq 1 ]] || fail "--dry-run: not one message: $(cat "$work/err.txt")"
  [[ ! -e $work/out ]] || fail "the folder was created"
  echo "bad input on one rank ended both with status 2, one message, nothing written"
  ;;
signal)
  "${mpirun[@]}" -np 2 "$seastate" run --scenario "$scenario" --out "$work/out" --frames 100000 \
    --compression none > /dev/null 2> "$work/err.txt" &
  launcher=$!
  while [[ $(find "$work/out" -maxdepth 1 -name 'surface_*.vtp' 2>/dev/null | wc -l) -lt 6 ]]; do
    kill -0 $launcher 2>/dev/null || fail "the run ended early: $(cat "$work/err.txt")"
    sleep 0.05
  done
  rank1=""
  for pid in $(pgrep -P $launcher); do
    if tr '\0' '\n' < "/proc/$pid/environ" | grep -qx "OMPI_COMM_WORLD_RANK=1"; then rank1=$pid; fi
  done
  [[ -n $rank1 ]] || fail "rank 1 not found"
  kill -TERM "$rank1"
  start=$(date +%s%N)
  wait $launcher
  status=$?
  elapsed=$((($(date +%s%N) - start) / 1000000))
  [[ $status -eq 143 ]] || fail "status $status, expected 143: $(cat "$work/err.txt")"
  grep -q "stopped by SIGTERM after" "$work/err.txt" || fail "no stop message"
  frames=$($check_series "$work/out" 6) || fail "series broken: $frames"
  no_temporaries "$work/out"
  [[ -z $(unlisted_frames "$work/out") ]] || fail "unlisted frames: $(unlisted_frames "$work/out")"
  [[ $elapsed -lt 5000 ]] || fail "stopping took $elapsed ms"
  echo "SIGTERM to rank 1 stopped both ranks in $elapsed ms with $frames frames listed"
  ;;
singleton)
  "$seastate" run --scenario "$scenario" --out "$work/serial" --frames 4 > /dev/null || fail serial
  "${mpirun[@]}" -np 1 "$seastate" run --scenario "$scenario" --out "$work/one" --frames 4 \
    > /dev/null || fail "one rank"
  same_files "$work/serial" "$work/one"
  ;;
tiled)
  "$seastate" run --scenario "$scenario" --out "$work/serial" --fixed-grid --arrays all \
    > /dev/null || fail "serial fixed-grid run"
  "${mpirun[@]}" -np 2 "$seastate" run --scenario "$scenario" --out "$work/tiled" --fixed-grid \
    --arrays all --split space > /dev/null || fail "tiled run"
  no_temporaries "$work/tiled"
  for f in "$work"/serial/components*; do
    cmp -s "$f" "$work/tiled/$(basename "$f")" || fail "$(basename "$f") differs"
  done
  cmp -s "$work/serial/spectrum.csv" "$work/tiled/spectrum.csv" || fail "spectrum.csv differs"
  /usr/bin/python3 "$here/check_tiled.py" "$work/serial" "$work/tiled" 2 || fail "read-back"
  # --force replaces a tiled series: no .pvtp or piece of it is left.
  "$seastate" run --scenario "$scenario" --out "$work/tiled" --frames 2 --force > /dev/null ||
    fail "serial run over the tiled series"
  [[ -z $(find "$work/tiled" -name '*.pvtp' -o -name 'surface_*_*.vtp') ]] ||
    fail "--force left pieces of the tiled series"
  ;;
idle)
  "${mpirun[@]}" -np 2 "$seastate" run --scenario "$scenario" --out "$work/out" --frames 100000 \
    --compression none --threads 1 > /dev/null 2> "$work/err.txt" &
  launcher=$!
  while [[ $(find "$work/out" -maxdepth 1 -name 'surface_*.vtp' 2>/dev/null | wc -l) -lt 6 ]]; do
    kill -0 $launcher 2>/dev/null || fail "the run ended early: $(cat "$work/err.txt")"
    sleep 0.05
  done
  declare -A rank_pid
  for pid in $(pgrep -P $launcher); do
    for r in 0 1; do
      if tr '\0' '\n' < "/proc/$pid/environ" | grep -qx "OMPI_COMM_WORLD_RANK=$r"; then
        rank_pid[$r]=$pid
      fi
    done
  done
  # On any failure below: resume both ranks and end the run before the folder is removed.
  trap 'kill -CONT "${rank_pid[@]}" 2>/dev/null; kill -TERM "${rank_pid[@]}" 2>/dev/null;
        wait $launcher; rm -rf "$work"' EXIT
  [[ -n ${rank_pid[0]:-} && -n ${rank_pid[1]:-} ]] || fail "ranks not found"
  cpu_ns() { # time on a CPU of every thread of process $1 (ns, from the scheduler's own count)
    cat /proc/"$1"/task/*/schedstat | awk '{ ns += $1 } END { printf "%d\n", ns }'
  }
  window_s=2
  for held in 0 1; do
    waiting=$((1 - held))
    kill -STOP "${rank_pid[$held]}"
    sleep 0.5 # the waiting rank writes the frames it may write ahead, then waits
    before=$(cpu_ns "${rank_pid[$waiting]}")
    start=$(date +%s%N)
    sleep $window_s
    used_ms=$((($(cpu_ns "${rank_pid[$waiting]}") - before) / 1000000))
    wall_ms=$((($(date +%s%N) - start) / 1000000))
    kill -CONT "${rank_pid[$held]}"
    echo "rank $waiting waiting for rank $held: $used_ms ms of CPU in $wall_ms ms"
    # Sleeping waits cost 0.5-2.5 % of a core here; a rank spinning in OpenMPI's polling takes
    # a whole core when one is free, and 10-15 % even on this loaded 2-core machine.
    [[ $((used_ms * 20)) -lt $wall_ms ]] ||
      fail "rank $waiting used $used_ms ms of CPU in $wall_ms ms while it waited"
    sleep 0.3
  done
  kill -TERM "${rank_pid[1]}"
  wait $launcher
  status=$?
  [[ $status -eq 143 ]] || fail "status $status, expected 143: $(cat "$work/err.txt")"
  ;;
*)
  fail "unknown case $case_name"
  ;;
esac
