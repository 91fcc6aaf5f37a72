#!/usr/bin/env bash
# What `graintwin twin` and `graintwin make-synthetic` know before their simulation starts is
# said then, on stderr, before the first phase ends, and recorded: the rig's plausibility
# warnings (a 4 mm fill of 5 mm grains, a unit slip) and the recording's fallbacks (a frame
# declared missing) in the twin's metrics.json warnings, the plausibility warning in
# make-synthetic's truth.json warnings and README. make-synthetic's manifest states
# files.frame_count, the frames it wrote. The runs name their phases as they end. ~20 s.
source "$(dirname "$0")/cli_expect.sh"
rig="$src/datasets/rigs/slump-small.toml"
material="$src/datasets/materials/washed-coal-dry.toml"
plausibility="fill.height_mm = 4 mm is below 2 particle diameters (10 mm; mean diameter 5 mm)"
missing="1 frame is missing from the recording, as files.missing_frames says: frames/frame_0007.png (frame 7)"
# The line of the first match of the fixed string $1 in $work/log (0: none).
line_of() { grep -nFm1 -- "$1" "$work/log" | cut -d: -f1 || true; }
said_before_run() {  # WHAT WARNING: printed, and before the first phase ended
  local at end
  at=$(line_of "warning: $2")
  end=$(line_of "fill ended at t = ")
  [ -n "$at" ] || fail "$1: the warning is not on stderr"
  [ -n "$end" ] || fail "$1: no phase end on stderr"
  [ "$at" -lt "$end" ] || fail "$1: the warning comes after the simulation"
}

accepts "make-synthetic with a 4 mm fill" \
  timeout 300 "$bin" make-synthetic "$rig" --material "$material" --set fill.height_mm=4 \
  -o "$work/syn"
said_before_run "make-synthetic" "$plausibility"
grep -q "^make-synthetic: slump ended at t = " "$work/log" || fail "make-synthetic: no slump phase end"
grep -Fq "\"$plausibility" "$work/syn/truth.json" || fail "make-synthetic: not in truth.json"
grep -Fq "| warning | $plausibility" "$work/syn/README.md" || fail "make-synthetic: not in README.md"
frames=$(ls "$work/syn/frames" | grep -c '^frame_[0-9]*\.png$')
grep -q "^frame_count = $frames\$" "$work/syn/manifest.toml" ||
  fail "make-synthetic: manifest.toml does not state frame_count = $frames"

cp -r "$src/datasets/examples/slump-small-synthetic" "$work/rec"
rm "$work/rec/frames/frame_0007.png"
sed -i 's/^frames = "frames\/frame_%04d.png"$/&\nmissing_frames = [7]/' "$work/rec/manifest.toml"
accepts "twin with a declared missing frame and a 4 mm fill" \
  timeout 300 "$bin" twin "$work/rec" --set fill.height_mm=4 --replicates 2 --figures 1 \
  -o "$work/report"
said_before_run "twin, the recording's warning" "$missing"
said_before_run "twin, the plausibility warning" "$plausibility"
grep -q "^twin: replicates 1-2 of 2: slump ended at t = " "$work/log" ||
  fail "twin: the phase end does not name the replicates"
grep -Fq "\"$missing" "$work/report/metrics.json" || fail "twin: recording warning not in metrics.json"
grep -Fq "\"$plausibility" "$work/report/metrics.json" || fail "twin: plausibility not in metrics.json"
echo "warnings said before the runs and recorded; phases named; frame_count stated"
