#!/usr/bin/env bash
# One run per output folder (core/include/graintwin/core/output_folder_lock.h): while another
# process holds the folder's lock (here flock(1), holding the lock file of a run that says it is
# pid 999999), the rig form of sim, cor-search, twin and make-synthetic exit with code 2 naming
# that pid, at once (before any simulation) and without touching the folder.
source "$(dirname "$0")/cli_expect.sh"
material="$src/datasets/materials/washed-coal-dry.toml"
holders=()
trap 'for p in "${holders[@]}"; do kill "$p" 2>/dev/null; done; rm -rf "$work"' EXIT

# Holds lock file $1 (written first as a run's would be) until the script ends.
hold() {
  printf 'pid 999999\ncommand graintwin sim elsewhere\nstarted 2026-12-22T00:00:00Z\n' > "$1"
  # The subshell becomes the sleep, holding the lock on fd 9 (no output pipe kept open).
  ( exec 9>>"$1" && flock 9 && exec sleep 300 ) > /dev/null 2>&1 &
  holders+=($!)
  for _ in $(seq 100); do  # until flock(1) holds it
    flock -n "$1" true 2>/dev/null || return 0
    sleep 0.05
  done
  fail "flock(1) did not take $1"
}
in_use="is in use by another graintwin run \(pid 999999: graintwin sim elsewhere"

mkdir -p "$work/rig" "$work/cor" "$work/twin"
echo '{"completed": true}' > "$work/rig/summary.json"
echo '{}' > "$work/twin/metrics.json"
hold "$work/rig/.graintwin.lock"
hold "$work/cor/.graintwin.lock"
hold "$work/twin/.graintwin.lock"
hold "$work/.recording.graintwin.lock"

refuses "sim slump-small into a held folder" "'--output': '$work/rig' $in_use" \
  timeout 20 "$bin" sim "$src/datasets/rigs/slump-small.toml" --material "$material" -o "$work/rig"
refuses "sim drop-test into a held folder" "$in_use" \
  timeout 20 "$bin" sim "$src/datasets/rigs/drop-test.toml" --material "$material" -o "$work/rig"
refuses "cor-search into a held folder" "$in_use" \
  timeout 20 "$bin" cor-search "$src/datasets/rigs/drop-test.toml" --material "$material" \
  -o "$work/cor"
refuses "twin into a held folder" "'--output': '$work/twin' $in_use" \
  timeout 20 "$bin" twin "$src/datasets/examples/slump-small-synthetic" -o "$work/twin"
refuses "make-synthetic onto a held target" "'-o': '$work/recording' $in_use" \
  timeout 20 "$bin" make-synthetic "$src/datasets/rigs/slump-small.toml" --material "$material" \
  -o "$work/recording"
refuses "make-synthetic onto a held target, with a trailing slash" "$in_use" \
  timeout 20 "$bin" make-synthetic "$src/datasets/rigs/slump-small.toml" --material "$material" \
  -o "$work/recording/"

[ "$(cat "$work/rig/summary.json")" = '{"completed": true}' ] ||
  fail "a refused run changed the holder's summary.json"
[ -f "$work/twin/metrics.json" ] || fail "a refused twin removed the holder's metrics.json"
[ ! -e "$work/recording" ] || fail "a refused make-synthetic created its target"
ls -A "$work/cor" | grep -qv '^.graintwin.lock$' && fail "a refused cor-search wrote into the folder"
ls -A "$work" | grep -q '^\.recording\.tmp' && fail "a refused make-synthetic left a temporary folder"

echo "sim (rigs), cor-search, twin and make-synthetic refuse a folder another run holds (exit 2, pid named)"
