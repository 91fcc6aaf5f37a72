#!/usr/bin/env bash
# The numeric options of `graintwin vision` are finite, in range and, where they refer to the
# image, inside it (app/number_check.h); anything else exits with code 2 naming the option,
# never with an internal check (exit 1), an OpenCV assertion or a silently wrong result. On the
# bundled 400 x 300 px example at 2 px/mm.
source "$(dirname "$0")/cli_expect.sh"
ex="$src/datasets/examples/slump-small-synthetic"
img="$ex/frames/frame_0013.png"
bg=(--background "$ex/frames/background.png")
profile=("$bin" vision profile "$img" "${bg[@]}" --scale 2)
video=("$bin" vision video "$ex/frames/frame_%04d.png" --scale 2 --fps 10 --mode onset)
drum=("$bin" vision drum "$img" --scale 2)
finite="expected a finite number in"

refuses "--grid-mm nan" "'--grid-mm': $finite \[0\.25, 20\]" "${profile[@]}" --grid-mm nan
refuses "--grid-mm 1e-9" "'--grid-mm': $finite .*found 1e-09" "${profile[@]}" --grid-mm 1e-9
refuses "--grid-mm 1e9" "'--grid-mm': $finite .*found 1e\+09" "${profile[@]}" --grid-mm 1e9
refuses "--window nan 0.5" "'--window': $finite \[0, 1\) \(LOW" "${profile[@]}" --window nan 0.5
refuses "hopper --grid-mm nan" "'--grid-mm': $finite" \
  "$bin" vision hopper "$img" --scale 2 --grid-mm nan
refuses "--base-row nan" "'--base-row': $finite \[0, 299\] \(a row of the 400 x 300 px image\)" \
  "${profile[@]}" --base-row nan
refuses "--base-row 1e9" "'--base-row': $finite \[0, 299\]" "${profile[@]}" --base-row 1e9
refuses "--scale nan" "'--scale': $finite .*found nan" "$bin" vision profile "$img" "${bg[@]}" --scale nan
refuses "--scale 1e300" "'--scale': $finite" "$bin" vision profile "$img" "${bg[@]}" --scale 1e300
refuses "--fill-height-mm nan" "'--fill-height-mm': $finite" "${profile[@]}" --fill-height-mm nan
refuses "--fps nan" "'--fps': $finite .*found nan" \
  "$bin" vision video "$ex/frames/frame_%04d.png" --fps nan --mode onset
refuses "video --base-row 1e9" "'--base-row': $finite" "${video[@]}" --base-row 1e9
refuses "--first-index -2" "--first-index" "${video[@]}" --first-index -2
refuses "--radius-range 100 10" "'--radius-range': $finite \[100, 150\] \(MAX" \
  "${drum[@]}" --radius-range 100 10
refuses "--radius-range -5 -1" "'--radius-range': $finite \[10, 150\] \(MIN" \
  "${drum[@]}" --radius-range -5 -1
refuses "--radius-range nan nan" "'--radius-range': $finite" "${drum[@]}" --radius-range nan nan
refuses "--centre nan 150" "'--centre': $finite \[0, 399\]" "${drum[@]}" --centre nan 150 --radius 50
refuses "--radius nan" "'--radius': $finite" "${drum[@]}" --centre 200 150 --radius nan
refuses "--radius 1e6" "'--radius': $finite \[10, 149\] .*inside" \
  "${drum[@]}" --centre 200 150 --radius 1e6
# --roi inside the image, named as given (it was refused under the manifest's key, camera.roi).
inside="the region must end inside the 400 x 300 px image"
refuses "--roi 300 0 200 100" "'--roi': $finite \[1, 100\] \(W, px: $inside\), found 200" \
  "${profile[@]}" --roi 300 0 200 100
grep -q "camera.roi" "$work/log" && fail "--roi 300 0 200 100: names camera.roi"
refuses "--roi 0 250 100 100" "'--roi': $finite \[1, 50\] \(H" "${profile[@]}" --roi 0 250 100 100
refuses "--roi -5 0 100 100" "'--roi': $finite \[0, 399\] \(X: a column" \
  "${profile[@]}" --roi -5 0 100 100
refuses "--roi 0 300 100 100" "'--roi': $finite \[0, 299\] \(Y: a row" \
  "${profile[@]}" --roi 0 300 100 100
refuses "hopper --roi" "'--roi': $finite" "$bin" vision hopper "$img" --scale 2 --roi 0 0 500 100
refuses "video --roi" "'--roi': $finite" "${video[@]}" --roi 0 0 401 300
refuses "--roi 0 0 0 100" "'--roi': width and height must be positive" "${profile[@]}" --roi 0 0 0 100
refuses "--radius without --centre" "--radius requires --centre" "${drum[@]}" --radius 50
# No circle in the range: the option named is the real one.
refuses "no circle found" "'--radius-range': no drum circle" "${drum[@]}" --radius-range 10 20
grep -q -- "--drum-radius" "$work/log" && fail "no circle found: names --drum-radius"
# The bounds themselves are accepted (2 px/mm carries rounding: half a pixel is 0.25 mm).
accepts "--grid-mm 0.25" "${profile[@]}" --grid-mm 0.25
accepts "--grid-mm 20" "${profile[@]}" --grid-mm 20
accepts "--base-row 299" "${profile[@]}" --base-row 299
accepts "--roi 0 0 400 300" "${profile[@]}" --roi 0 0 400 300
accepts "--centre 200 150 --radius 149" "${drum[@]}" --centre 200 150 --radius 149
echo "vision refuses non-finite and out-of-range numbers with exit code 2, naming the option"
