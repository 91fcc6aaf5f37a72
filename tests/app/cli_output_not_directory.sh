#!/usr/bin/env bash
# The rig forms of `graintwin sim RIG --material M -o OUTDIR`, cor-search and twin refuse an
# OUTDIR that exists as a file, or lies below one, with exit code 2 naming -o's option and the
# path (app/output_directory.h), not a filesystem error (exit 1) - and before any simulation.
source "$(dirname "$0")/cli_expect.sh"
material="$src/datasets/materials/washed-coal-dry.toml"
echo "not a folder" > "$work/afile"
not_dir="'--output': '$work/afile' exists and is not a directory"

for rig in slump-small hopper-small drop-test drum-84mm; do
  refuses "sim $rig -o FILE" "$not_dir \(the output folder\)" \
    timeout 60 "$bin" sim "$src/datasets/rigs/$rig.toml" --material "$material" -o "$work/afile"
done
refuses "sim -o FILE/sub" "$not_dir \(the output folder's parent\)" \
  timeout 60 "$bin" sim "$src/datasets/rigs/slump-small.toml" --material "$material" \
  -o "$work/afile/sub"
refuses "cor-search -o FILE" "$not_dir" \
  timeout 60 "$bin" cor-search "$src/datasets/rigs/drop-test.toml" --material "$material" \
  -o "$work/afile"
refuses "twin -o FILE" "$not_dir" \
  timeout 60 "$bin" twin "$src/datasets/examples/slump-small-synthetic" -o "$work/afile"
[ "$(cat "$work/afile")" = "not a folder" ] || fail "the file given as -o was changed"
echo "sim (rig form), cor-search and twin refuse a file as the output folder with exit code 2"
