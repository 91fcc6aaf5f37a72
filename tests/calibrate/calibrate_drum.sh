# A short coarse campaign on the two real GranuDrum photos jointly (issue 22): particle
# sliding and rolling friction (EDEM rolling convention), grains 4x the measured size (464
# spheres), 0.3 s of turning and a 0.3 s window, 4 start sets + 2 replicates (12
# simulations of about 6 s each, two at a time). The campaign is killed with SIGKILL after its
# third run and resumed; it must end with every run done, an interval for each parameter
# inside its range, the identifiability verdict, a calibrated material and the before/after
# twins of both photos. The figures are a coarse level's, not a calibration to quote.
#   bash calibrate_drum.sh GRAINTWIN SOURCE_DIR
. "$(dirname "$0")/../app/cli_expect.sh"
. "$(dirname "$0")/kill_campaign.sh"
ex="$src/datasets/examples/granudrum-mcc"
args=(calibrate "$ex/15rpm" "$ex/45rpm" --material "$ex/mcc.toml"
      --param particle_particle.static_friction=0.2:0.9
      --param particle_particle.rolling_friction=0.01:0.3
      --set particles.size_scale=4 --set measure.settle_time_s=0.3 --set measure.window_s=0.3
      --budget 12 --start-runs 4 --replicates 2 --seed 3 --threads 1 --jobs 2)
# On a busy machine the third run may not be done within 60 s: the campaign is killed then,
# with runs pending all the same.
killAfterRuns 3 "$work/calib" "$bin" "${args[@]}" -o "$work/calib"
accepts "resume" "$bin" calibrate --resume "$work/calib"
python3 - "$work/calib" <<'PY' || fail "calibration.json"
import json, sys
d = sys.argv[1]
c = json.load(open(d + "/calibration.json"))
runs = json.load(open(d + "/campaign.json"))["runs"]
assert all(r["status"] == "done" for r in runs), [r["status"] for r in runs]
assert c["simulations"] == 12, c["simulations"]
for p, (lo, hi) in zip(c["parameters"], [(0.2, 0.9), (0.01, 0.3)]):
    a, b = p["interval95"]
    assert lo <= a <= p["median"] <= b <= hi, p
    print(f"{p['key']} = {p['median']:.3f} (95 % interval {a:.3f} to {b:.3f})")
print("identifiable:", c["identifiable"], [v.get("text", v) for v in c["verdicts"]])
PY
[ -s "$work/calib/material.toml" ] || fail "no calibrated material.toml"
grep -q "static_friction = .*# calibrated: 95 % interval" "$work/calib/material.toml" ||
  fail "material.toml without the calibrated value's interval"
[ -s "$work/calib/report.html" ] || fail "no report.html"
echo "drum campaign: resumed after SIGKILL and finished"
