#!/usr/bin/env bash
# The camera options of `graintwin make-synthetic` are finite and in the ranges of docs/twin.md
# (app/cmd_twin.cpp: checkSyntheticCamera), checked before the rig runs: NaN, zero, negative and
# huge values exit with code 2 naming the option. CLI::PositiveNumber let NaN and 1e300 through
# (an endless frame list, a camera inside the pile), and --noise had no check.
source "$(dirname "$0")/cli_expect.sh"
synthetic=(timeout 60 "$bin" make-synthetic "$src/datasets/rigs/slump-small.toml"
           --material "$src/datasets/materials/washed-coal-dry.toml" -o "$work/out")
finite="expected a finite number in"

for v in nan 0 -1 1e300; do
  refuses "--fps $v" "'--fps': $finite \(0, 1000\] \(frames per second\)" "${synthetic[@]}" --fps "$v"
done
for v in nan 0 1e-9 1e300; do
  refuses "--mm-per-px $v" "'--mm-per-px': $finite \[0\.025, 25\] \(mm per px: the 400 px wide" \
    "${synthetic[@]}" --mm-per-px "$v"
done
refuses "--mm-per-px with --width 1000" "'--mm-per-px': $finite \[0\.01, 10\]" \
  "${synthetic[@]}" --width 1000 --mm-per-px 20
for v in 0 8 1000000; do
  refuses "--width $v" "'--width': $finite \[16, 16384\] \(px\)" "${synthetic[@]}" --width "$v"
done
refuses "--width nan" "--width" "${synthetic[@]}" --width nan
for v in 0 20 99999; do
  refuses "--height $v" "'--height': $finite \[32, 16384\]" "${synthetic[@]}" --height "$v"
done
for v in nan 0 10 1e300; do
  refuses "--focal-px $v" "'--focal-px': $finite \[200, 1e\+06\] \(px: from half the larger side" \
    "${synthetic[@]}" --focal-px "$v"
done
refuses "--focal-px with --height 1000" "'--focal-px': $finite \[500, 1e\+06\]" \
  "${synthetic[@]}" --height 1000 --focal-px 400
for v in nan -0.01 1.5 255; do
  refuses "--noise $v" "'--noise': $finite \[0, 1\] \(sensor noise sigma, a fraction of full" \
    "${synthetic[@]}" --noise "$v"
done
[ ! -e "$work/out" ] || fail "an output folder was written"
echo "make-synthetic refuses camera options outside their ranges with exit code 2"
