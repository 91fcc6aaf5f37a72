#!/usr/bin/env bash
# `graintwin vision profile --manifest M` takes the fill height for column_failed from the
# manifest's slump rig, [rig.fill] height_mm (docs/manifest.md), as ingest reads it. The bundled
# example's pile (24 mm high) is below 90 % of its 80 mm fill: failed; with a 20 mm fill it is
# not; a manifest without a rig leaves column_failed unknown (null); --fill-height-mm wins.
source "$(dirname "$0")/cli_expect.sh"
ex="$src/datasets/examples/slump-small-synthetic"
profile=("$bin" vision profile "$ex/frames/frame_0013.png" --background "$ex/frames/background.png")
column_failed() { grep -Eq "\"column_failed\": $1," "$work/log" || fail "$2: column_failed is not $1"; }

accepts "example manifest" "${profile[@]}" --manifest "$ex/manifest.toml"
column_failed true "80 mm fill"
sed 's/^height_mm = 80$/height_mm = 20/' "$ex/manifest.toml" > "$work/low-fill.toml"
grep -q "^height_mm = 20$" "$work/low-fill.toml" || fail "the example's [rig.fill] changed"
accepts "20 mm fill" "${profile[@]}" --manifest "$work/low-fill.toml"
column_failed false "20 mm fill"
accepts "--fill-height-mm" "${profile[@]}" --manifest "$ex/manifest.toml" --fill-height-mm 20
column_failed false "--fill-height-mm 20 over the manifest's 80 mm"
sed -n '/^\[camera\]$/,/^\[files\]$/p' "$ex/manifest.toml" | grep -v '^\[files\]$' > "$work/camera.toml"
accepts "camera-only manifest" "${profile[@]}" --manifest "$work/camera.toml"
column_failed null "camera-only manifest"
# A slump rig without its fill height is a manifest error naming the key.
sed '/^height_mm = 80$/d' "$ex/manifest.toml" > "$work/no-fill.toml"
refuses "slump rig without a fill height" "height_mm" "${profile[@]}" --manifest "$work/no-fill.toml"
echo "vision profile reads column_failed's fill height from the manifest's [rig.fill] height_mm"
