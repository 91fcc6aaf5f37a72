#!/usr/bin/env bash
# graintwin twin on the real GranuDrum photo at 15 rpm (datasets/examples/granudrum-mcc/), at a
# CI size: grains 4x the measured size (464 spheres in the 20 mm drum), 0.5 s of turning
# and a 0.5 s window, one replicate on one thread. Expects every drum metric in metrics.json
# with both sides where it has them, the photo's dynamic angle as vision measures it, the three
# figures, and the report rendered by headless Chromium with its images decoded and no console
# error (skipped without chromium); and the prediction at 30 rpm (one more run, no posterior).
set -u
bin="$1"; src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $1"; echo "--- stdout"; cat "$work/stdout"; echo "--- stderr"; cat "$work/stderr"; exit 1; }
touch "$work/stdout" "$work/stderr"
# Refused before any simulation, exit code 2, naming the key: a missing image, a file that is
# not an image, predictions for a slump recording.
refused() {  # refused PATTERN ARGS...
  local pattern="$1"
  shift
  "$bin" twin "$@" -o "$work/refused" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "exit code $rc for $*, expected 2"
  grep -Eq "$pattern" "$work/stderr" || fail "no '$pattern' for $*"
}
mkdir -p "$work/bad"
sed 's|averaged_image = .*|averaged_image = "missing.bmp"|' \
  "$src/datasets/examples/granudrum-mcc/15rpm/manifest.toml" > "$work/bad/manifest.toml"
refused "'files.averaged_image': no such file" "$work/bad"
sed 's|averaged_image = .*|averaged_image = "manifest.toml"|; s|material_file = .*|material_file = "'"$src"'/datasets/examples/granudrum-mcc/mcc.toml"|' \
  "$src/datasets/examples/granudrum-mcc/15rpm/manifest.toml" > "$work/bad/manifest.toml"
refused "manifest.toml" "$work/bad"
refused "'--predict-rpm'.*drum recordings only" "$src/datasets/examples/slump-small-synthetic" \
  --material "$src/datasets/materials/washed-coal-dry.toml" --predict-rpm 10
"$bin" twin "$src/datasets/examples/granudrum-mcc/15rpm" --threads 1 --replicates 1 \
  --set particles.size_scale=4 --set measure.settle_time_s=0.5 --set measure.window_s=0.5 \
  --set measure.sample_interval_s=0.05 --predict-rpm 30 -o "$work/out" \
  > "$work/stdout" 2> "$work/stderr" || fail "twin failed"
grep -Eq "^  predicted 30 rpm: dynamic angle [0-9.]+ \+- [0-9.]+ deg \(posterior 0.00, scatter [0-9.]+; 1 runs\)" \
  "$work/stdout" || fail "no prediction at 30 rpm"
[ -s "$work/out/predictions.json" ] || fail "no predictions.json"
for f in report.html metrics.json figures/drum_side_by_side.png figures/drum_surfaces.png \
         figures/drum_difference.png; do
  [ -s "$work/out/$f" ] || fail "no $f"
done
python3 - "$work/out/metrics.json" <<'PY' || fail "metrics.json"
import json, sys
j = json.load(open(sys.argv[1]))
m = j["metrics"]
assert j["drum"]["experiment"]["surface_x_mm"] and j["drum"]["simulation"]["surface_x_mm"]
for k in ["drum.surface_rmse_mm", "drum.dynamic_angle_deg", "drum.angle_upper_third_deg",
          "drum.angle_lower_third_deg", "drum.fill_fraction", "drum.area_disagreement"]:
    assert k in m, "missing " + k
a = m["drum.dynamic_angle_deg"]
exp, sim = a["experiment"], a["simulation"]
print(f"photo {exp:.2f} deg, simulation {sim:.2f} deg, RMSE {m['drum.surface_rmse_mm']['value']:.2f} mm,"
      f" pixels disagreeing {m['drum.area_disagreement']['value']:.2f} %")
# The photo at 15 rpm: the vision test's value (tests/vision/test_drum_photos.cpp).
assert 30 < exp < 45, exp
assert 10 < sim < 60, sim
assert abs(a["value"] - (sim - exp)) < 1e-6
assert 0 <= m["drum.area_disagreement"]["value"] <= 100
PY
if command -v chromium > /dev/null; then
  probe='<script>addEventListener("load",function(){var i=Array.prototype.slice.call(document.images);var d=i.filter(function(x){return x.complete?x.naturalWidth>0:false;}).length;var p=document.createElement("pre");p.id="probe";p.textContent="images="+i.length+" decoded="+d+" metrics="+document.querySelectorAll("table#metrics tr").length;document.body.appendChild(p);});</script>'
  sed "s|</body>|$probe</body>|" "$work/out/report.html" > "$work/out/probe.html"
  timeout 120 chromium --headless --disable-gpu --no-sandbox --no-first-run \
    --disable-extensions --disable-background-networking --virtual-time-budget=5000 \
    --enable-logging=stderr --v=0 --user-data-dir="$work/chromium-profile" \
    --dump-dom "file://$work/out/probe.html" > "$work/dom.html" 2> "$work/chromium.log"
  line=$(grep -o 'images=[0-9]* decoded=[0-9]* metrics=[0-9]*' "$work/dom.html") ||
    fail "no probe result"
  read -r n d t < <(echo "$line" | sed 's/images=\([0-9]*\) decoded=\([0-9]*\) metrics=\([0-9]*\)/\1 \2 \3/')
  [ "$n" -ge 4 ] && [ "$d" -eq "$n" ] || fail "report: $d of $n images decoded"
  [ "$t" -ge 7 ] || fail "report: $t rows in the metrics table"
  ! grep -q ":CONSOLE" "$work/chromium.log" || fail "console messages: $(grep :CONSOLE "$work/chromium.log")"
  echo "report rendered by chromium: $d of $n images, $t metric rows"
fi
echo "drum twin: ok"
