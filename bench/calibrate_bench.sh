#!/bin/bash
# Calibration benchmarks (issue 20; figures in docs/performance.md): each case makes synthetic
# recordings with known parameters (other seeds than the fit's, sensor noise on), calibrates,
# and prints the runs used, the wall time and each parameter's error against the truth.
#   bench/calibrate_bench.sh [GRAINTWIN_BINARY] [OUTDIR] [CASE ...]
# Cases: mu_r (three repeat small-slump recordings), mu_r_one (one recording, 4 hidden values:
# the interval's coverage), joint_one_slump (mu_s and mu_r from one slump: flagged as not
# separately identifiable), cohesion (C_e of a moist slump, washed-coal-7.5wb, truth 2e6 J/m^3,
# fitted on a log range).
set -u
cd "$(dirname "$0")/.."
B=$(realpath "${1:-build/app/graintwin}")
O=${2:-/tmp/graintwin-calibrate-bench}
shift 2 2>/dev/null
CASES=("${@:-mu_r mu_r_one joint_one_slump cohesion}")
mkdir -p "$O"
rig=datasets/rigs/slump-small.toml
mat=datasets/materials/washed-coal-dry.toml
recording() {  # recording DIR SEED --set ... : a small-slump recording with sensor noise
  local dir="$1" seed="$2"
  shift 2
  [ -f "$dir/manifest.toml" ] && return 0
  "$B" make-synthetic "$rig" --material "$mat" "$@" --seed "$seed" --fps 10 --mm-per-px 0.5 \
    --width 400 --height 300 --focal-px 3000 --noise 0.01 -o "$dir" > "$dir.log" 2>&1
}
report() {  # report CALIB_DIR TRUTH... : runs, wall time, estimate and error per parameter
  python3 - "$@" <<'PY'
import json, sys
c = json.load(open(sys.argv[1] + "/calibration.json"))
print(f"  {c['simulations']} simulations, {c['simulation_wall_time_s']:.0f} s of simulation, "
      f"ended: {c['end_reason']}")
for p, t in zip(c["parameters"], sys.argv[2:]):
    t = float(t); lo, hi = p["interval95"]
    print(f"  {p['key']} = {p['median']:.4g} [{lo:.4g}, {hi:.4g}], truth {t:.4g}, "
          f"error {100 * (p['median'] - t) / t:+.1f} %, covered {lo <= t <= hi}")
for v in c["verdicts"]:
    print("  verdict:", v["text"])
PY
}
timed() {  # timed NAME CMD... : runs CMD, prints its wall time
  local name="$1" t0=$(date +%s)
  shift
  "$@" > "$O/$name.log" 2>&1 || echo "  FAILED: see $O/$name.log"
  echo "  wall time $(( $(date +%s) - t0 )) s"
}
for c in ${CASES[@]}; do
  case "$c" in
    mu_r)
      echo "mu_r from three repeat recordings (truth 0.25), budget 30:"
      for s in 101 202 303; do recording "$O/mur-rec-$s" "$s" --set mu_r=0.25; done
      rm -rf "$O/mur"
      timed mur "$B" calibrate "$O"/mur-rec-{101,202,303} --material "$mat" \
        --param particle_particle.rolling_friction=0.02:0.5 --budget 30 --start-runs 4 \
        --replicates 2 --seed 7 -o "$O/mur"
      report "$O/mur" 0.25 ;;
    mu_r_one)
      for truth in 0.06 0.12 0.2 0.3; do
        echo "mu_r from one recording (truth $truth), budget 16:"
        recording "$O/one-rec-$truth" 404 --set "mu_r=$truth"
        rm -rf "$O/one-$truth"
        timed "one-$truth" "$B" calibrate "$O/one-rec-$truth" --material "$mat" \
          --param particle_particle.rolling_friction=0.02:0.5 --budget 16 --seed 3 \
          -o "$O/one-$truth"
        report "$O/one-$truth" "$truth"
      done ;;
    joint_one_slump)
      echo "mu_s and mu_r from one slump (truth 0.5, 0.15), budget 24:"
      recording "$O/joint-rec" 505 --set mu_s=0.5 --set mu_r=0.15
      rm -rf "$O/joint"
      timed joint "$B" calibrate "$O/joint-rec" --material "$mat" \
        --param particle_particle.static_friction=0.2:1.0 \
        --param particle_particle.rolling_friction=0.02:0.5 --budget 24 --seed 3 -o "$O/joint"
      report "$O/joint" 0.5 0.15 ;;
    cohesion)
      echo "cohesion energy density from two moist slumps (truth 2e6 J/m^3), budget 24:"
      moist=datasets/materials/washed-coal-7.5wb.toml
      for s in 606 707; do
        [ -f "$O/coh-rec-$s/manifest.toml" ] ||
          "$B" make-synthetic "$rig" --material "$moist" --set cohesion_j_m3=2e6 --seed "$s" \
            --fps 10 --mm-per-px 0.5 --width 400 --height 300 --focal-px 3000 --noise 0.01 \
            -o "$O/coh-rec-$s" > "$O/coh-rec-$s.log" 2>&1
      done
      rm -rf "$O/coh"
      timed coh "$B" calibrate "$O"/coh-rec-{606,707} --material "$moist" \
        --param particle_particle.cohesion_energy_density_j_m3=2e5:2e7:log --budget 24 \
        --seed 3 -o "$O/coh"
      report "$O/coh" 2e6 ;;
    *) echo "unknown case $c"; exit 2 ;;
  esac
done
