#!/bin/bash
# The seed's slump configurations with the seed's parameter sets (issue 4, trends 1-6 of
# shared/reference/rigs.md): runs each with `graintwin sim RIG --material MATERIAL --set ...`
# two at a time, then prints a Markdown table of fill, bulk density, angle, height.
#   bench/seed_slump_table.sh [GRAINTWIN_BINARY] [OUTDIR]
set -u
cd "$(dirname "$0")/.."
B=${1:-build/app/graintwin}
O=${2:-/tmp/graintwin-seed-slump}
mkdir -p "$O"
RUNS=(
  "d60_r006|slump-60mm|washed-coal-dry|mu_r=0.006"
  "d60_r05|slump-60mm|washed-coal-dry|mu_r=0.05"
  "d60_r1|slump-60mm|washed-coal-dry|"
  "d60_r1_e78|slump-60mm|washed-coal-dry|cor=0.78"
  "d60_s8|slump-60mm|washed-coal-dry|mu_s=0.8"
  "d60_s8_r006|slump-60mm|washed-coal-dry|mu_s=0.8 mu_r=0.006"
  "d100_r1|slump-100mm|washed-coal-dry|"
  "d100_r05|slump-100mm|washed-coal-dry|mu_r=0.05"
  "m60_75_c3|slump-60mm|washed-coal-7.5wb|"
  "m100_75_c175|slump-100mm|washed-coal-7.5wb|cohesion_j_m3=1.75e6"
  "m100_15_c3|slump-100mm|washed-coal-15wb|"
  "m100_15_c5|slump-100mm|washed-coal-15wb|cohesion_j_m3=5e6"
)
run() {
  IFS='|' read -r name rig mat sets <<< "$1"
  local args=()
  for s in $sets; do args+=(--set "$s"); done
  "$B" sim "datasets/rigs/$rig.toml" --material "datasets/materials/$mat.toml" "${args[@]}" \
    --set run.snapshot_interval_s=0 --threads 1 --no-vtk -o "$O/$name" > "$O/$name.log" 2>&1
}
for ((i = 0; i < ${#RUNS[@]}; i += 2)); do
  run "${RUNS[i]}" &
  [ $((i + 1)) -lt ${#RUNS[@]} ] && run "${RUNS[i + 1]}" &
  wait
done
python3 - "$O" "${RUNS[@]}" <<'PY'
import json, os, sys
out = sys.argv[1]
print("| run | rig | material | --set | fill mm | bulk density kg/m^3 | angle deg (stderr) | pile height mm | base diameter mm | column failed |")
print("|" + "---|" * 10)
for spec in sys.argv[2:]:
    name, rig, mat, sets = spec.split("|")
    p = os.path.join(out, name, "summary.json")
    if not os.path.exists(p):
        print(f"| {name} | {rig} | {mat} | {sets} | failed: see {name}.log |||||")
        continue
    d = json.load(open(p))
    print(f"| {name} | {rig} | {mat} | {sets} | {d['fill_height_mm']:.0f} | {d['bulk_density_kg_m3']:.0f} | "
          f"{d['angle_of_repose_deg']:.1f} ({d['angle_fit_stderr_deg']:.1f}) | {d['pile_height_mm']:.1f} | "
          f"{d['base_diameter_mm']:.0f} | {'yes' if d['column_failed'] else 'no'} |")
PY
