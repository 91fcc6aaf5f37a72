#!/usr/bin/env bash
# `graintwin vision` refuses what it cannot measure with exit code 2 and a message saying what
# is wrong and what to give, never an angle that looks valid or a crash (exit 1): a pile cut by
# the frame, an empty rig, a 1 x 1 image (not blamed on --grid-mm), an output in a folder that
# does not exist (no source-file path in the message). A folder of photos is measured in one
# run: a JSON and an overlay per photo and summary.csv, then exit code 2 naming how many were
# refused. On the bundled 400 x 300 px example at 2 px/mm (a few seconds).
source "$(dirname "$0")/cli_expect.sh"
ex="$src/datasets/examples/slump-small-synthetic"
img="$ex/frames/frame_0013.png"
profile=("$bin" vision profile "$img" --scale 2)

refuses "cut by the side" "the pile is cut by the left side of the frame" \
  "${profile[@]}" --roi 150 0 250 300
refuses "cut by the top" "the pile is cut by the top of the frame" \
  "${profile[@]}" --roi 0 240 400 60
refuses "empty rig" "not a pile seen from the side" \
  "$bin" vision profile "$ex/frames/background.png" --scale 2
# A 1 x 1 px PNG.
echo "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGMwMjICAAEwAJfodshVAAAAAElFTkSuQmCC" |
  base64 -d > "$work/dot.png"
refuses "1 x 1 image" "the image is 1 x 1 px: too small to measure" \
  "$bin" vision profile "$work/dot.png" --scale 2
grep -q -- "--grid-mm" "$work/log" && fail "1 x 1 image: blamed on --grid-mm"
refuses "output in a missing folder" "'--overlay': the folder .*/nowhere does not exist" \
  "${profile[@]}" --overlay "$work/nowhere/overlay.png"
grep -q "\.cpp" "$work/log" && fail "output in a missing folder: names a source file"
refuses "-o in a missing folder" "'--output': the folder .*/nowhere does not exist" \
  "${profile[@]}" -o "$work/nowhere/profile.csv"
accepts "the settled pile, scale only" "${profile[@]}" --json "$work/one.json"
grep -q '"method": "width_jump"' "$work/one.json" || fail "the base plate is not found: $(cat "$work/one.json")"
# The whole frames folder: the column and the collapse are no piles at rest (refused), the
# last frames are measured.
refuses "a folder with refusals" "of 15 photos were not measured; summary.csv says why" \
  "$bin" vision profile "$ex/frames" --scale 2 -o "$work/batch"
[ "$(wc -l < "$work/batch/summary.csv")" -eq 16 ] || fail "summary.csv: $(cat "$work/batch/summary.csv")"
grep -q "^.*frame_0013.png,measured," "$work/batch/summary.csv" || fail "frame_0013 not measured"
[ -s "$work/batch/frame_0013.json" ] && [ -s "$work/batch/frame_0013_overlay.png" ] ||
  fail "frame_0013's JSON or overlay missing"
grep -q '"error"' "$work/batch/background.json" || fail "background.json has no error"
accepts "a pattern of measured frames" \
  "$bin" vision profile "$ex/frames/frame_001[23].png" --scale 2 -o "$work/two"
[ "$(wc -l < "$work/two/summary.csv")" -eq 3 ] || fail "two frames: $(cat "$work/two/summary.csv")"
echo "vision refuses the wrong kind of image with exit code 2 and measures folders"
