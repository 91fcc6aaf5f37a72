#!/usr/bin/env bash
# `graintwin twin` and `make-synthetic` take --threads in [0, 1024] (0: all), the range of
# `sim --threads`; a negative count or one above the limit exits with code 2 naming --threads.
source "$(dirname "$0")/cli_expect.sh"
rig="$src/datasets/rigs/drum-84mm.toml"  # make-synthetic would refuse it, after --threads
material="$src/datasets/materials/washed-coal-dry.toml"
for n in -1 1025; do
  refuses "twin --threads $n" "--threads: Value $n not in range 0 to 1024" \
    timeout 60 "$bin" twin "$work/no-such-recording" --threads "$n" -o "$work/out"
  refuses "make-synthetic --threads $n" "--threads: Value $n not in range 0 to 1024" \
    timeout 60 "$bin" make-synthetic "$rig" --material "$material" --threads "$n" -o "$work/out"
done
[ ! -e "$work/out" ] || fail "an output folder was written"
echo "twin and make-synthetic refuse --threads outside [0, 1024] with exit code 2"
