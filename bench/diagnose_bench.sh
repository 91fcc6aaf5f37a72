#!/bin/bash
# Diagnosis benchmarks (issue 21; figures in docs/performance.md): runs the heavy cases of
# tests/diagnose/diagnose_cases.sh and prints, per case, the simulations (campaigns and twins),
# the wall time, the verdict, the gap before and after and the named strength against the truth.
#   bench/diagnose_bench.sh [GRAINTWIN_BINARY] [OUTDIR] [CASE ...]
# Cases: cohesion_slump, rolling_slump, wall_friction_hopper, null_slump (all by default).
set -u
cd "$(dirname "$0")/.."
B=$(realpath "${1:-build/app/graintwin}")
O=${2:-/tmp/graintwin-diagnose-bench}
shift 2 2>/dev/null
CASES=("${@:-cohesion_slump rolling_slump wall_friction_hopper null_slump}")
mkdir -p "$O"
for c in ${CASES[@]}; do
  start=$(date +%s)
  bash tests/diagnose/diagnose_cases.sh "$B" "$PWD" "$c" "$O" > "$O/$c.log" 2>&1
  rc=$?
  wall=$(( $(date +%s) - start ))
  python3 - "$O/$c/diag/diagnosis.json" "$c" "$wall" "$rc" <<'PY'
import json, os, sys
path, case, wall, rc = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
if not os.path.exists(path):
    print(f"case={case} rc={rc} wall_s={wall} (no diagnosis.json)"); sys.exit(0)
d = json.load(open(path))
named = d["named_effects"][0] if d["named_effects"] else None
strength = (f" {named['strength']['key']}={named['strength']['median']:.4g}"
            f" [{named['strength']['interval95'][0]:.4g}, {named['strength']['interval95'][1]:.4g}]"
            if named and "strength" in named else "")
print(f"case={case} rc={rc} simulations={d['simulations']} twins={d['twin_simulations']} "
      f"wall_s={wall} verdict=\"{d['verdict']}\" named={named['effect'] if named else '-'}"
      f"{strength} gap={d['gap_before']:.3g}->{d['gap_after']:.3g} "
      f"shrink={100 * d['gap_shrink']:.0f}%")
PY
done
