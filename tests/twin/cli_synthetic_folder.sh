#!/usr/bin/env bash
# graintwin make-synthetic writes its recording into a temporary folder beside the target and
# renames it into place: an earlier recording in the target is replaced as a whole (no stale
# frames of it remain), while an existing folder that is not a recording (or a file) is refused
# with exit code 2, before any simulation, and left as it was.
set -u
bin="$1"; src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $1"; cat "$work/log"; exit 1; }
rig="$src/datasets/rigs/slump-small.toml"
material="$src/datasets/materials/washed-coal-dry.toml"
# Not a recording: refused, untouched, in well under the run's time.
mkdir -p "$work/mine"
echo "my notes" > "$work/mine/notes.txt"
timeout -k 5 60 "$bin" make-synthetic "$rig" --material "$material" -o "$work/mine" > "$work/log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "non-empty folder: exit code $rc, expected 2"
grep -q "$work/mine" "$work/log" || fail "non-empty folder: the path is not named"
grep -q "not empty" "$work/log" || fail "non-empty folder: the reason is not said"
[ "$(cat "$work/mine/notes.txt")" = "my notes" ] || fail "non-empty folder: it was changed"
[ "$(ls -A "$work/mine")" = "notes.txt" ] || fail "non-empty folder: files were added"
echo "a file" > "$work/afile"
timeout -k 5 60 "$bin" make-synthetic "$rig" --material "$material" -o "$work/afile" > "$work/log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "a file as -o: exit code $rc, expected 2"
# An earlier recording (the bundled example) with a stale frame: replaced whole.
cp -r "$src/datasets/examples/slump-small-synthetic" "$work/rec"
cp "$work/rec/frames/frame_0000.png" "$work/rec/frames/frame_9999.png"
echo stale > "$work/rec/stale.txt"
timeout -k 5 300 "$bin" make-synthetic "$rig" --material "$material" --seed 1 --fps 10 \
  --mm-per-px 0.5 --width 400 --height 300 --focal-px 3000 --noise 0 -o "$work/rec" \
  > "$work/log" 2>&1 || fail "make-synthetic over an earlier recording failed"
[ ! -e "$work/rec/frames/frame_9999.png" ] || fail "a stale frame of the earlier recording remains"
[ ! -e "$work/rec/stale.txt" ] || fail "a stale file of the earlier recording remains"
[ -f "$work/rec/manifest.toml" ] && [ -f "$work/rec/frames/background.png" ] ||
  fail "the new recording is incomplete"
leftovers=$(ls -A "$work" | grep -c '\.tmp\.' || true)
[ "$leftovers" -eq 0 ] || fail "temporary folders remain: $(ls -A "$work")"
echo "make-synthetic replaces an earlier recording whole and refuses other folders"
