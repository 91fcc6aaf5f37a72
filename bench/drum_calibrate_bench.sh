#!/bin/bash
# The GranuDrum campaign on the two real photos (issue 22; figures in docs/performance.md and
# docs/calibrate.md): particle sliding and rolling friction (EDEM rolling convention) fitted to
# the 15 and 45 rpm photos jointly at the exploring level (grains 2x: about 4,400 spheres),
# then the confirmation at the real size (grains 1x: about 30,000) of the start and the
# calibrated material for both photos, and the predictions at 10 and 30 rpm with the
# posterior's uncertainty. Not CI: hours on 2 cores.
#   bench/drum_calibrate_bench.sh [GRAINTWIN_BINARY] [OUTDIR] [STAGE ...]
# Stages (default all, in order): campaign (resumable: run the script again after a kill, or
# SIGKILL, and it resumes the campaign from its store), predict, confirm.
# Environment: LEVEL (particles.size_scale of the campaign, default 2), BUDGET (simulations,
# default 38: 8 start sets and 3 replicates and 8 proposals for two photos), JOBS (default 2).
set -u
cd "$(dirname "$0")/.."
B=$(realpath "${1:-build/app/graintwin}")
O=${2:-/tmp/graintwin-drum-bench}
shift 2 2>/dev/null
STAGES=("${@:-campaign predict confirm}")
LEVEL=${LEVEL:-2}
BUDGET=${BUDGET:-38}
JOBS=${JOBS:-2}
ex=datasets/examples/granudrum-mcc
mkdir -p "$O"
timed() {  # timed NAME CMD... : runs CMD, prints its wall time
  local name="$1" t0
  shift
  t0=$(date +%s)
  "$@" > "$O/$name.log" 2>&1
  local rc=$?
  echo "$name: exit $rc, $(( $(date +%s) - t0 )) s (log $O/$name.log)"
  return $rc
}
for stage in ${STAGES[*]}; do
  case "$stage" in
    campaign)
      if [ -f "$O/calib/campaign.json" ]; then
        timed campaign-resume "$B" calibrate --resume "$O/calib"
      else
        timed campaign "$B" calibrate "$ex/15rpm" "$ex/45rpm" --material "$ex/mcc.toml" \
          --param particle_particle.static_friction=0.1:1.0 \
          --param particle_particle.rolling_friction=0.005:0.4 \
          --set particles.size_scale="$LEVEL" --budget "$BUDGET" --replicates 3 --seed 1 \
          --jobs "$JOBS" --threads 1 -o "$O/calib"
      fi
      python3 - "$O/calib" <<'PY'
import json, sys
c = json.load(open(sys.argv[1] + "/calibration.json"))
print(f"  {c['simulations']} simulations, {c['simulation_wall_time_s']:.0f} s of simulation, "
      f"ended: {c['end_reason']}, identifiable: {c['identifiable']}")
for p in c["parameters"]:
    lo, hi = p["interval95"]
    print(f"  {p['key']} = {p['median']:.4g} [{lo:.4g}, {hi:.4g}]")
for v in c["verdicts"]:
    print("  verdict:", v["text"])
PY
      ;;
    predict)
      timed predict "$B" twin "$ex/15rpm" --material "$O/calib/material.toml" \
        --set particles.size_scale="$LEVEL" --replicates 1 --threads "$JOBS" \
        --predict-rpm 10 --predict-rpm 30 --posterior "$O/calib/calibration.json" \
        -o "$O/predict"
      grep "predicted" "$O/predict.log"
      ;;
    confirm)  # the real size: one run per photo for the start and the calibrated material
      for m in start calibrated; do
        mat=$ex/mcc.toml
        [ "$m" = calibrated ] && mat=$O/calib/material.toml
        for r in 15 45; do
          timed "confirm-$m-$r" "$B" twin "$ex/${r}rpm" --material "$mat" \
            --set particles.size_scale=1 --replicates 1 --threads "$JOBS" -o "$O/confirm-$m-$r"
          grep -E "drum\.(surface_rmse|dynamic_angle|area)" "$O/confirm-$m-$r.log"
        done
      done
      ;;
    *) echo "unknown stage $stage"; exit 2 ;;
  esac
done
