#!/usr/bin/env bash
# Bad-input battery: runs seastate once per line of cases.tsv and checks the exit status, that
# stderr is one line holding the expected text, that stdout is empty, and that nothing was
# written (the case's folder lists the same files, with the same contents, before and after).
# Usage: run.sh SEASTATE CASES_TSV REPORT_FILE [SHARD/SHARDS]
# With SHARD/SHARDS (say 2/4) it runs every SHARDS-th case from the SHARD-th (1-based), so that
# ctest can run the battery as several tests side by side.
set -uo pipefail

seastate=$(realpath "$1")
cases=$2
report=$3
shard=${4:-1/1}
shard_index=$((${shard%/*} - 1))
shard_count=${shard#*/}
line_number=0
here=$(cd "$(dirname "$cases")" && pwd)
tried=0
passed=0
failures=()

# Tokens in the argument column: @IN@ the committed bad scenarios, @W@ the case's own folder
# (made fresh for every case; seastate runs inside it), @OUT@ an output folder in it that must
# not appear, @EMPTY@ an empty argument, @NL@ and @BEL@ a newline and a bell character inside an argument (the message
# column spells them \n and \x07, as seastate quotes them). The case's folder also holds:
# binary.json (random bytes), huge.json (sparse, 17 MiB), adir.json (a directory),
# unreadable.json (mode 000; the case runs as nobody, since root reads it anyway), full/ (an
# earlier export that must stay untouched), planted/ (an earlier export with a symlink named like
# a frame, pointing at file.txt), file.txt, fifo.json (a FIFO nobody writes to), loop.json (a
# symbolic link to itself), dangling.json (a link to nothing), linkdir.json (a link to adir.json)
# and bell<BEL>.json (a directory).
prepare() {
  local w=$1
  head -c 4096 /dev/urandom > "$w/binary.json"
  truncate -s 17M "$w/huge.json"
  mkdir "$w/adir.json"
  printf '{"seed": 1}' > "$w/unreadable.json"
  chmod 000 "$w/unreadable.json"
  mkdir "$w/full"
  printf 'an earlier frame\n' > "$w/full/surface_000000.vtp"
  printf 'not a folder\n' > "$w/file.txt"
  mkdir "$w/planted"
  printf 'an earlier frame\n' > "$w/planted/surface_000000.vtp"
  ln -s ../file.txt "$w/planted/surface_000001.vtp"
  mkfifo "$w/fifo.json"
  ln -s loop.json "$w/loop.json"
  ln -s missing.json "$w/dangling.json"
  ln -s adir.json "$w/linkdir.json"
  mkdir "$w/bell"$'\a'".json"
}

# Files with one huge token, made only for the cases that name them (they take a moment): a speed
# of 15 MiB of digits, a seed of 1 MiB of digits, 1 MiB strings unterminated, with a control
# character, with a bad escape, a 1 MiB spectrum model name, a CSV spectrum whose S is 1 MiB of
# digits.
prepare_long() {
  local w=$1 args=$2 digits
  [[ $args == *long-* ]] || return 0
  digits=$(head -c 1048576 /dev/zero | tr '\0' '9')
  [[ $args == *long-speed.json* ]] && { printf '{"wind": [{"time": 0, "speed": '
    head -c 15728640 /dev/zero | tr '\0' '9'; printf ', "direction": 0}]}'; } > "$w/long-speed.json"
  [[ $args == *long-seed.json* ]] && printf '{"seed": %s}' "$digits" > "$w/long-seed.json"
  [[ $args == *long-unterminated.json* ]] && printf '{"description": "%s' "$digits" > "$w/long-unterminated.json"
  [[ $args == *long-control.json* ]] && printf '{"description": "%s\001"}' "$digits" > "$w/long-control.json"
  [[ $args == *long-escape.json* ]] && printf '{"description": "%s\\q"}' "$digits" > "$w/long-escape.json"
  [[ $args == *long-model.json* ]] && printf '{"spectrum": {"model": "%s"}}' "$digits" > "$w/long-model.json"
  [[ $args == *long-spectrum.csv* ]] && printf 'f,S\n0.1,%sx\n' "$digits" > "$w/long-spectrum.csv"
  return 0
}

# A measured scenario whose 38 kB .gz holds 3 MB of records, on a grid just under the memory cap
# without them (for the cases that name it).
prepare_measured() {
  local w=$1 args=$2 ndbc=$here/../../data/ndbc/41010w2019part.txt.gz
  [[ $args == *measured-many.json* ]] || return 0
  { zcat "$ndbc" | head -1; yes "$(zcat "$ndbc" | sed -n 2p)" | head -n 9000; } | gzip -1 > "$w/41010w2001.txt.gz"
  printf '%s\n' '{"spectrum": {"model": "measured", "file": "41010w2001.txt.gz"}, "wind": [{"time": 0}],' \
    '"grid": {"cells": 1088, "levels": 5}, "output": {"arrays": ["Height"]}}' > "$w/measured-many.json"
}

# Text inputs with a hexadecimal number in them, made for the cases that name them.
prepare_hex() {
  local w=$1 args=$2
  [[ $args == *hex-spectrum.csv* ]] && printf 'f,S\n0.05,0.5\n0x10,1\n0.2,0.1\n' > "$w/hex-spectrum.csv"
  [[ $args == *hex.data_spec* ]] && printf '%s\n%s\n' \
    '#YY  MM DD hh mm Sep_Freq  < spec_1 (freq_1) spec_2 (freq_2) spec_3 (freq_3) ... >' \
    '2020 06 08 03 50 0.225 0.100 (0.033) 0x10 (0.038) 0.200 (0.043)' > "$w/hex.data_spec"
  [[ $args == *hex-record.csv* ]] && printf 't,eta\n0,0.1\n0.5,0x10\n1,0.2\n' > "$w/hex-record.csv"
  [[ $args == *two-gauges.csv* ]] && printf 't (s),eta_1 (m),dx_1 (m),dz_1 (m),folded_1,eta_2 (m),dx_2 (m),dz_2 (m),folded_2\n0,0.1,0,0,0,0.2,0,0,0\n' > "$w/two-gauges.csv"
  # Inputs that once made the model's outputs NaN or inf.
  [[ $args == *huge-density.csv* ]] && printf 'f,S\n0.05,1e100\n0.1,1e100\n0.2,1e100\n' > "$w/huge-density.csv"
  [[ $args == *huge-frequency.csv* ]] && printf 'f,S\n0.05,1\n0.1,1\n1e300,1\n' > "$w/huge-frequency.csv"
  [[ $args == *huge-density-scenario.json* ]] && printf '%s\n' \
    '{"spectrum": {"model": "measured", "file": "huge-density.csv"}, "wind": [{"time": 0}]}' \
    > "$w/huge-density-scenario.json" &&
    printf 'f,S\n0.05,1e100\n0.1,1e100\n0.2,1e100\n' > "$w/huge-density.csv"
  [[ $args == *huge-record.csv* ]] && printf 't,eta\n0,1e200\n0.5,-1e200\n1,1e200\n1.5,-1e200\n' > "$w/huge-record.csv"
  return 0
}

snapshot() { # every path below $1 with its size and checksum
  (cd "$1" && find . -mindepth 1 -printf '%p %y %s\n' | sort && find . -type f -perm -u+r \
    -exec md5sum {} + 2>/dev/null | sort)
}

while IFS=$'\t' read -r name status message args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  line_number=$((line_number + 1))
  (((line_number - 1) % shard_count == shard_index)) || continue
  tried=$((tried + 1))
  w=$(mktemp -d)
  chmod 755 "$w"
  prepare "$w"
  args=${args//@IN@/$here/scenarios}
  args=${args//@OUT@/$w/out}
  args=${args//@W@/$w}
  read -r -a argv <<< "$args"
  [[ "$args" == "-" ]] && argv=()
  for i in "${!argv[@]}"; do
    argv[i]=${argv[i]//@NL@/$'\n'}
    argv[i]=${argv[i]//@BEL@/$'\a'}
    [[ ${argv[i]} == @EMPTY@ ]] && argv[i]=""
  done
  message=${message//@W@/$w}
  prepare_long "$w" "$args"
  prepare_hex "$w" "$args"
  prepare_measured "$w" "$args"
  before=$(snapshot "$w")
  runner=()
  if [[ "$args" == *unreadable.json* ]]; then
    runner=(setpriv --reuid=nobody --regid=nogroup --clear-groups)
  fi
  (cd "$w" && timeout 60 "${runner[@]}" "$seastate" "${argv[@]}" > "$w.stdout" 2> "$w.stderr")
  got=$?
  after=$(snapshot "$w")
  problems=()
  [[ "$got" == "$status" ]] || problems+=("exit status $got, expected $status")
  [[ -s "$w.stdout" ]] && problems+=("stdout not empty: $(head -c 200 "$w.stdout")")
  grep -qF -- "$message" "$w.stderr" || problems+=("stderr lacks '$message'")
  [[ $(wc -l < "$w.stderr") -eq 1 ]] || problems+=("stderr is not one line")
  # A message quotes a token cut short, never the whole of it.
  [[ $(wc -c < "$w.stderr") -le 1000 ]] || problems+=("stderr is $(wc -c < "$w.stderr") bytes long")
  [[ "$before" == "$after" ]] || problems+=("files changed: $(diff <(echo "$before") <(echo "$after") | head -5 | tr '\n' ' ')")
  if [[ ${#problems[@]} -eq 0 ]]; then
    passed=$((passed + 1))
  else
    failures+=("$name: ${problems[*]} [stderr: $(head -c 300 "$w.stderr")]")
  fi
  chmod -R u+rwx "$w"
  rm -rf "$w" "$w.stdout" "$w.stderr"
done < "$cases"

for f in "${failures[@]}"; do
  echo "FAIL $f"
done
mkdir -p "$(dirname "$report")"
echo "bad inputs: $tried tried, $passed passed" | tee "$report"
[[ $tried -ge 10 && $passed -eq $tried ]]
