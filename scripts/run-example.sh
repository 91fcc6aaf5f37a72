#!/usr/bin/env bash
# From a fresh clone: installs dependencies, builds, and runs the main job on the bundled
# example: `graintwin twin` on the synthetic slump recording datasets/examples/slump-small-synthetic
# (vision on its frames, the same rig simulated, both compared; docs/twin.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out=out/example-twin
./build/app/graintwin twin datasets/examples/slump-small-synthetic \
  --material datasets/materials/washed-coal-dry.toml -o "$out"
echo "report: $out/report.html (open in a browser), metrics: $out/metrics.json, figures: $out/figures/"
