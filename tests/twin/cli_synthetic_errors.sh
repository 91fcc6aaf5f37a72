#!/usr/bin/env bash
# graintwin make-synthetic refuses what it cannot record, before any simulation: a rig of
# another type (a drum) names the file and rig.type and says which types it takes; a missing
# rig file is named. Both exit 2 and write no output folder.
set -u
bin="$1"; src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $1"; cat "$work/log"; exit 1; }
"$bin" make-synthetic "$src/datasets/rigs/drum-84mm.toml" \
  --material "$src/datasets/materials/washed-coal-dry.toml" -o "$work/drum" > "$work/log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "drum rig: exit code $rc, expected 2"
grep -q "drum-84mm.toml" "$work/log" || fail "drum rig: the file is not named"
grep -q "'rig.type'" "$work/log" || fail "drum rig: the key is not named"
grep -q "slump or hopper" "$work/log" || fail "drum rig: the accepted types are not said"
[ ! -e "$work/drum" ] || fail "drum rig: an output folder was written"
"$bin" make-synthetic "$work/no-such-rig.toml" \
  --material "$src/datasets/materials/washed-coal-dry.toml" -o "$work/none" > "$work/log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "missing rig: exit code $rc, expected 2"
grep -q "no-such-rig.toml" "$work/log" || fail "missing rig: the file is not named"
[ ! -e "$work/none" ] || fail "missing rig: an output folder was written"
echo "make-synthetic refuses a drum rig and a missing rig file with exit code 2"
