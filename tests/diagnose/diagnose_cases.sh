# The heavy diagnosis cases of issue 21, each asserting the named effect, the gap shrinking by
# at least 70 % (the sum of squared normalised residuals, after against before) and the fitted
# strength within 25 % of the truth (the null case: "no missing effect", nothing added, fewer
# simulations than a diagnosis that tries candidates). Recordings made here with make-synthetic
# from a truth material (sensor noise on, seeds no fit uses); the MODEL given to diagnose lacks
# the truth's effect. Not in CTest (tens of minutes each on 2 cores).
#   bash diagnose_cases.sh GRAINTWIN SOURCE_DIR CASE [KEEP_DIR]
#   CASE: cohesion_slump | rolling_slump | wall_friction_hopper | null_slump
. "$(dirname "$0")/../app/cli_expect.sh"
case_name="$3"
dir="${4:-$work}/$case_name"
mkdir -p "$dir"
slump="$src/datasets/rigs/slump-small.toml"
hopper="$src/datasets/rigs/hopper-small.toml"
dry="$src/datasets/materials/washed-coal-dry.toml"
camera=(--fps 10 --mm-per-px 0.5 --width 400 --height 300 --focal-px 3000 --noise 0.01)
record() {  # record NAME RIG SEED --set ... : one synthetic recording of the truth
  local name="$1" rig="$2" seed="$3"
  shift 3
  [ -e "$dir/$name/manifest.toml" ] && return
  accepts "make-synthetic $name" "$bin" make-synthetic "$rig" --material "$dry" "$@" \
    --seed "$seed" "${camera[@]}" -o "$dir/$name"
}
common=(--jobs 2 --threads 1 --start-runs 4 --replicates 2 --seed 11)
case "$case_name" in
  cohesion_slump)  # moist coal (linear cohesion) seen by the dry model, mu_r free
    truth_key=particle_particle.cohesion_energy_density_j_m3; truth=3e6; effect=linear_cohesion
    # Two repeat recordings: one small pile's flanks differ by up to 10 deg from each other.
    for s in 101 202; do
      record "rec-$s" "$slump" "$s" --set contact_models.cohesion_model=linear \
        --set "cohesion_j_m3=$truth"
    done
    model="$dry"; extra=(--param mu_r=0.02:0.5 --budget 60 --candidates 2) ;;
  rolling_slump)  # rolling resistance hidden: the model has rolling model "none", mu_s free
    truth_key=particle_particle.rolling_friction; truth=0.2; effect=rolling_resistance
    record rec-101 "$slump" 101 --set "mu_r=$truth"
    sed 's/^rolling_model = "edem".*/rolling_model = "none"/' "$dry" > "$dir/model.toml"
    model="$dir/model.toml"; extra=(--param mu_s=0.2:1.0 --budget 48 --candidates 3) ;;
  wall_friction_hopper)  # smooth walls (0.2) seen by a model with the grains' 0.6 at the walls
    truth_key=particle_boundary.static_friction; truth=0.2; effect=particle_wall_friction
    record rec-101 "$hopper" 101 --set "particle_boundary.static_friction=$truth"
    model="$dry"; extra=(--param mu_r=0.02:0.5 --set particle_boundary.static_friction=0.6
                         --budget 36 --candidates 2) ;;
  null_slump)  # the truth is the model: nothing is missing
    effect=""
    record rec-101 "$slump" 101
    model="$dry"; extra=(--param mu_r=0.02:0.5 --budget 36 --candidates 2) ;;
  *) echo "unknown case $case_name"; exit 2 ;;
esac
start=$(date +%s)
if [ -e "$dir/diag/diagnose.toml" ]; then
  accepts "diagnose --resume" "$bin" diagnose --resume "$dir/diag"
else
  accepts "diagnose" "$bin" diagnose "$dir"/rec-* --material "$model" "${extra[@]}" "${common[@]}" \
    -o "$dir/diag"
fi
echo "$case_name: diagnose took $(( $(date +%s) - start )) s"
python3 - "$dir/diag/diagnosis.json" "$effect" "${truth_key:-}" "${truth:-0}" <<'PY' || fail "$case_name"
import json, sys
d = json.load(open(sys.argv[1])); effect, key, truth = sys.argv[2], sys.argv[3], float(sys.argv[4])
print(f"verdict: {d['verdict']} ({d['verdict_text']})")
print(f"gap {d['gap_before']:.2f} -> {d['gap_after']:.2f} ({100 * d['gap_shrink']:.0f} % smaller); "
      f"{d['simulations']} simulations, {d['twin_simulations']} twins, "
      f"{d['simulation_wall_time_s']:.0f} s of simulation")
if not effect:
    assert d["verdict"] == "no missing effect" and d["named_effects"] == []
    assert d["simulations"] < d["budget"]
    sys.exit(0)
assert d["verdict"] == "missing effect", "the verdict is " + d["verdict"]
named = d["named_effects"][0]
assert named["effect"] == effect, "named " + named["effect"]
assert d["gap_shrink"] >= 0.70, "the gap shrank by less than 70 %"
s = named["strength"]
lo, hi = s["interval95"]
print(f"{s['key']} = {s['median']:.4g} (95 % interval {lo:.4g} to {hi:.4g}), truth {truth:g}")
assert s["key"] == key
assert abs(s["median"] - truth) <= 0.25 * truth, "the strength is off by more than 25 %"
PY
echo "$case_name: passed"
