#!/usr/bin/env bash
# A rig run's inputs on the command line: a bad --set value exits 2 naming the --set argument
# (not a line of the rig file), and an implausible dimension (a 4 mm fill of 5 mm grains, a unit
# slip) is a warning on stderr and in summary.json's warnings, the run going on (exit 0; a few s).
source "$(dirname "$0")/cli_expect.sh"
material="$src/datasets/materials/washed-coal-dry.toml"
slump="$src/datasets/rigs/slump-small.toml"

refuses "sim slump-small --set fill.height_mm=tall" \
  "^error: --set fill.height_mm=tall \(overriding $slump\): 'fill.height_mm': expected a number, found a string$" \
  timeout 30 "$bin" sim "$slump" --material "$material" --set fill.height_mm=tall -o "$work/bad"
refuses "sim slump-small --set mu_s=-1 (a short name, a material key)" \
  "^error: --set particle_particle.static_friction=-1 \(overriding $material\): 'particle_particle.static_friction': value -1 is out of range" \
  timeout 30 "$bin" sim "$slump" --material "$material" --set mu_s=-1 -o "$work/bad"
[ ! -e "$work/bad" ] || fail "a run refused for its --set left its output folder"

accepts "sim slump-small with a 4 mm fill" \
  timeout 120 "$bin" sim "$slump" --material "$material" --set fill.height_mm=4 --no-vtk \
  -o "$work/low"
warning="fill.height_mm = 4 mm is below 2 particle diameters (10 mm; mean diameter 5 mm): implausible for this rig, a unit error?"
grep -Fq "warning: $warning" "$work/log" || fail "no plausibility warning on stderr"
grep -Fq "\"$warning" "$work/low/summary.json" || fail "no plausibility warning in summary.json"
grep -Fq '"completed": true' "$work/low/summary.json" || fail "the run did not complete"
echo "a bad --set value names --set; an implausible fill height is a warning (stderr, summary.json)"
