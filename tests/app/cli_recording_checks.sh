#!/usr/bin/env bash
# One recording check for ingest and the twin (ingest/frames.h): a copy of the bundled
# slump-small example with frame 7 deleted, then with frame 12 truncated, is refused by
# `graintwin ingest` and by `graintwin twin` (before any simulation) with exit code 2 and the
# same error line, the gap by `graintwin vision video` on the frame pattern too (exit 2, the
# missing frame named); `graintwin inspect` of a missing file says that it does not exist.
# Seconds.
source "$(dirname "$0")/cli_expect.sh"
example="$src/datasets/examples/slump-small-synthetic"
same_error() {  # WHAT: the error lines of the last two logs must be equal
  [ "$(grep -m1 'error' "$work/ingest.log")" = "$(grep -m1 'error' "$work/log")" ] ||
    { echo "FAIL: $1: ingest and twin differ"; cat "$work/ingest.log" "$work/log"; exit 1; }
}
cp -r "$example" "$work/gap"
rm "$work/gap/frames/frame_0007.png"
refuses "ingest, a gap" "frames/frame_0007.png \(frame 7\)" "$bin" ingest "$work/gap" -o "$work/gap.h5"
cp "$work/log" "$work/ingest.log"
refuses "twin, a gap" "frames/frame_0007.png \(frame 7\)" "$bin" twin "$work/gap" -o "$work/gap-report"
same_error "a gap"
[ ! -e "$work/gap.h5" ] && [ ! -e "$work/gap-report" ] || fail "output written for a gap"
refuses "vision video, a gap" "frames/frame_0007.png \(frame 7\).*runs from .*frame_0000.png to .*frame_0013.png" \
  "$bin" vision video "$work/gap/frames/frame_%04d.png" --scale 2 --fps 10 --mode onset

cp -r "$example" "$work/truncated"
head -c 2000 "$example/frames/frame_0012.png" > "$work/truncated/frames/frame_0012.png"
refuses "ingest, a truncated frame" "frame_0012.png.*cannot decode the image" \
  "$bin" ingest "$work/truncated" -o "$work/truncated.h5"
cp "$work/log" "$work/ingest.log"
refuses "twin, a truncated frame" "frame_0012.png.*cannot decode the image" \
  "$bin" twin "$work/truncated" -o "$work/truncated-report"
same_error "a truncated frame"

refuses "inspect, a missing file" "no-such\.h5.*the file does not exist" \
  "$bin" inspect "$work/no-such.h5"
echo "PASS"
