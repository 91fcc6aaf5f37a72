#!/usr/bin/env bash
# From a fresh clone: installs dependencies, builds, and runs the main job on the bundled
# example. Until the twin workflow exists this is a bundled simulation.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out=out/example-settle
./build/app/graintwin sim datasets/examples/settle-box.toml -o "$out"
echo "results: $out/result.h5, $out/summary.json, $out/vtk/ (open in ParaView)"
