# mu_r alone from three repeat recordings of the small slump (issue 20's first case): three
# synthetic recordings made with mu_r = TRUTH (seeds other than any run's, sensor noise on),
# calibrated from washed-coal-dry's mu_r over [0.02, 0.5] within a budget of 30 simulations;
# the estimate must lie within 10 % of the truth and its 95 % interval hold it.
#   bash calibrate_slump_mu_r.sh GRAINTWIN SOURCE_DIR [TRUTH] [KEEP_DIR]
. "$(dirname "$0")/../app/cli_expect.sh"
truth="${3:-0.25}"
dir="${4:-$work}"  # KEEP_DIR: the recordings and the campaign stay there
mkdir -p "$dir"
rig="$src/datasets/rigs/slump-small.toml"
mat="$src/datasets/materials/washed-coal-dry.toml"
for seed in 101 202 303; do
  accepts "make-synthetic seed $seed" "$bin" make-synthetic "$rig" --material "$mat" \
    --set "particle_particle.rolling_friction=$truth" --seed "$seed" --fps 10 --mm-per-px 0.5 \
    --width 400 --height 300 --focal-px 3000 --noise 0.01 -o "$dir/rec-$seed"
done
start=$(date +%s)
accepts "calibrate" "$bin" calibrate "$dir/rec-101" "$dir/rec-202" "$dir/rec-303" \
  --material "$mat" --param particle_particle.rolling_friction=0.02:0.5 --budget 30 \
  --start-runs 4 --replicates 2 --seed 7 -o "$dir/calib"
echo "calibrate took $(( $(date +%s) - start )) s"
python3 - "$dir/calib/calibration.json" "$truth" <<'PY' || fail "estimate"
import json, sys
c = json.load(open(sys.argv[1])); truth = float(sys.argv[2])
p = c["parameters"][0]; lo, hi = p["interval95"]
print(f"mu_r = {p['median']:.4f} (95 % interval {lo:.4f} to {hi:.4f}), truth {truth}, "
      f"{c['simulations']} simulations, ended: {c['end_reason']}")
assert c["simulations"] <= 30, "over budget"
assert abs(p["median"] - truth) <= 0.10 * truth, "estimate off by more than 10 %"
assert lo <= truth <= hi, "the 95 % interval misses the truth"
PY
grep -q "rolling_friction = .*# calibrated: 95 % interval" "$dir/calib/material.toml" ||
  fail "material.toml without the calibrated value's interval"
[ -s "$dir/calib/report.html" ] || fail "no report.html"
# The report as a person sees it: headless Chromium lays out its plots (convergence, the trace)
# and tables (the estimate, the sensitivities, the twins before and after).
if command -v chromium > /dev/null; then
  probe='<script>addEventListener("load",function(){var n=0;document.querySelectorAll("svg").forEach(function(s){var b=s.getBBox();if(b.width>100)if(b.height>100)n++;});var p=document.createElement("pre");p.id="probe";p.textContent="laid="+n+" tables="+document.querySelectorAll("table#parameters,table#sensitivities,table#before-after").length;document.body.appendChild(p);});</script>'
  sed "s|</body>|$probe</body>|" "$dir/calib/report.html" > "$dir/calib/probe.html"
  timeout 120 chromium --headless --disable-gpu --no-sandbox --no-first-run \
    --disable-extensions --disable-background-networking --virtual-time-budget=5000 \
    --user-data-dir="$dir/chromium-profile" --dump-dom "file://$dir/calib/probe.html" \
    > "$dir/dom.html" 2> "$dir/chromium.log"
  grep -o 'laid=[0-9]* tables=[0-9]*' "$dir/dom.html" > "$work/log" || fail "no probe result"
  read -r laid tables < <(sed 's/laid=\([0-9]*\) tables=\([0-9]*\)/\1 \2/' "$work/log")
  [ "$laid" -ge 2 ] && [ "$tables" -eq 3 ] || fail "report: $laid plots laid out, $tables tables"
  echo "report rendered by chromium: $laid plots laid out, $tables tables"
fi
echo "mu_r calibration: within 10 % and covered"
