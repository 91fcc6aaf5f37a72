# The null case (issue 21), CI-sized: a small slump recording made with the model itself
# (washed-coal-dry, another seed, sensor noise on) is diagnosed with that model (mu_r free):
# the verdict must be "no missing effect", nothing added (material.toml is the model's own
# calibration), in fewer simulations than a diagnosis that tries a candidate. The diagnosis is
# killed with SIGKILL during its baseline and resumed: the runs finished before the kill are
# kept as they were. The report is laid out by headless Chromium.
#   bash diagnose_null.sh GRAINTWIN SOURCE_DIR [KEEP_DIR]
. "$(dirname "$0")/../app/cli_expect.sh"
dir="${3:-$work}"
mkdir -p "$dir"
rig="$src/datasets/rigs/slump-small.toml"
mat="$src/datasets/materials/washed-coal-dry.toml"
accepts "make-synthetic" "$bin" make-synthetic "$rig" --material "$mat" --seed 404 --fps 10 \
  --mm-per-px 0.5 --width 400 --height 300 --focal-px 3000 --noise 0.01 -o "$dir/rec-null"
# Budget 12, one candidate per round: each campaign's share is 6 (4 start runs, 2 replicates).
args=(diagnose "$dir/rec-null" --material "$mat" --param mu_r=0.02:0.5 --budget 12
      --candidates 1 --start-runs 4 --replicates 2 --seed 3 --jobs 2 --threads 1)
start=$(date +%s)
"$bin" "${args[@]}" -o "$dir/diag" > "$dir/killed.log" 2>&1 &
pid=$!
for _ in $(seq 3000); do
  [ "$(grep -c ' done:' "$dir/killed.log" 2>/dev/null)" -ge 2 ] && break
  sleep 0.2
done
kill -9 "$pid"
wait "$pid" 2>/dev/null
sleep 1
pgrep -f "$dir/diag/baseline/runs" > /dev/null && fail "twins of the killed diagnosis still run"
python3 - "$dir/diag/baseline/campaign.json" > "$dir/before-kill.txt" <<'PY'
import json, sys
for r in json.load(open(sys.argv[1]))["runs"]:
    if r["status"] == "done": print(r["id"], r["values"], r["seed"], r["results"])
PY
[ -s "$dir/before-kill.txt" ] || fail "no run had finished before the kill"
accepts "resume" "$bin" diagnose --resume "$dir/diag"
echo "diagnose (killed and resumed) took $(( $(date +%s) - start )) s"
python3 - "$dir/diag" "$dir/before-kill.txt" <<'PY' || fail "null case"
import json, sys
d = json.load(open(sys.argv[1] + "/diagnosis.json"))
runs = {r["id"]: r for r in json.load(open(sys.argv[1] + "/baseline/campaign.json"))["runs"]}
for line in open(sys.argv[2]):
    i = int(line.split()[0])
    r = runs[i]
    assert r["status"] == "done" and line.strip() == f'{i} {r["values"]} {r["seed"]} {r["results"]}', \
        f"run {i} changed by the resume"
a = d["rounds"][0]["adequacy"]
print(f"verdict: {d['verdict']}; chi-square {a['chi_square']:.2f} on {a['dof']}, p = {a['p_value']:.3f}; "
      f"{d['simulations']} simulations of a budget {d['budget']}, {d['twin_simulations']} twins")
assert d["verdict"] == "no missing effect", d["verdict_text"]
assert d["named_effects"] == []
assert a["adequate"] and a["p_value"] >= 0.01 and a["dof"] >= 3
# Fewer runs than a diagnosis trying a candidate: the baseline's share alone.
assert d["simulations"] == d["baseline_simulations"] <= 6 < d["budget"]
assert d["rounds"][0]["candidates"] == []
PY
grep -q "no missing effect" "$dir/diag/material.toml" || fail "material.toml without the verdict"
grep -Eq "^cohesion_model = .none." "$dir/diag/material.toml" || fail "an effect was added"
grep -q "rolling_friction = .*# calibrated: 95 % interval" "$dir/diag/material.toml" ||
  fail "material.toml is not the model's calibration"
. "$(dirname "$0")/../app/report_probe.sh"
# The residual bars, the gap plot and the two overlays (before and after); the gap and
# before-after tables.
if probe=$(report_probe "$dir/diag/report.html" "table#gap,table#before-after" 40 "$work"); then
  read -r laid tables <<< "$probe"
  [ "$laid" -ge 4 ] && [ "$tables" -eq 2 ] || fail "report: $laid plots laid out, $tables tables"
  echo "report rendered by chromium: $laid plots laid out, $tables tables"
elif [ $? -eq 1 ]; then
  fail "chromium gave no probe result"
fi
echo "null case: no missing effect, nothing added"
