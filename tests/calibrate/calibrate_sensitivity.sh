# graintwin calibrate --sensitivity end to end on the bundled small-slump recording: mu_r over
# 0.02-0.3 with the others fixed, 3 points x 2 seeds = 6 twins. rolling friction raises the pile
# (test_twin_slump.cpp: mu_r 0.005 against 0.1 lowers it by 26-35 %), so the study must find
# that mu_r moves the pile height upwards beyond the run-to-run scatter, say so in
# sensitivity.json and report.html with the seed's trends, and a resume of the finished study
# must write the same table without running anything. Bad input is refused first (exit 2).
# bash calibrate_sensitivity.sh GRAINTWIN SOURCE_DIR
. "$(dirname "$0")/../app/cli_expect.sh"
rec="$src/datasets/examples/slump-small-synthetic"
mat="$src/datasets/materials/washed-coal-dry.toml"
out="$work/sens"
refuses "one seed per point" "at least 2 seeds per point" \
  "$bin" calibrate --sensitivity "$rec" --material "$mat" --param mu_r=0.02:0.3 --replicates 1 -o "$out"
refuses "a budget below the design" "--budget.*3 points x 2 seeds x 1 recordings = 6" \
  "$bin" calibrate --sensitivity "$rec" --material "$mat" --param mu_r=0.02:0.3 --replicates 2 \
  --budget 5 -o "$out"
[ ! -e "$out/campaign.json" ] || fail "a refused study left a store"
accepts "the study" "$bin" calibrate --sensitivity "$rec" --material "$mat" \
  --param mu_r=0.02:0.3 --replicates 2 --jobs 2 -o "$out"
grep -q "sensitivity (6 simulations)" "$work/log" || fail "not 6 simulations"
python3 - "$out/sensitivity.json" <<'PY' || fail "sensitivity.json"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["schema"] == "graintwin-sensitivity" and j["seeds_per_point"] == 2, j["schema"]
assert j["simulations"] == 6 and len(j["runs"]) == 6
h = [e for e in j["effects"] if e["observable"].endswith(".pile_height_error_rel")]
assert len(h) == 1, [e["observable"] for e in j["effects"]]
h = h[0]
lo, hi = h["change_interval95"]
print("pile height vs mu_r: change %.2f mm, 95 %% [%.2f, %.2f], centre %.2f mm" %
      (h["change"], lo, hi, h["centre_mean"]))
assert h["moves"] and lo > 0, "mu_r must raise the pile beyond the scatter"
assert h["scatter_degrees_of_freedom"] == 3
assert [t["number"] for t in j["seed_trends"]] == list(range(1, 8))
assert j["seed_trends"][0]["status"] == "not tested"  # needs mu_s too
PY
grep -q "id='trends'" "$out/report.html" || fail "report.html has no trends table"
grep -q "id='plot-response-0'" "$out/report.html" || fail "report.html has no response plot"
cp "$out/sensitivity.json" "$work/first.json"
accepts "a resume of the finished study" "$bin" calibrate --resume "$out"
grep -q "calibrate: run " "$work/log" && fail "the resume ran a simulation again"
python3 - "$work/first.json" "$out/sensitivity.json" <<'PY' || fail "the resume changed the table"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for j in (a, b): j.pop("simulation_wall_time_s")
assert a == b
PY
echo "calibrate --sensitivity: mu_r moves the pile height, resume reproduces the table"
