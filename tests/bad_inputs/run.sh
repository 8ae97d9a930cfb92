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
# not appear, @NL@ and @BEL@ a newline and a bell character inside an argument (the message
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
  done
  message=${message//@W@/$w}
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
