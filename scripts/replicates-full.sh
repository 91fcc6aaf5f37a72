#!/usr/bin/env bash
# The scatter test of issue 19 with more replicates than CTest's (tests/twin/
# test_twin_replicates.cpp; default 16 per twin, about 3 min of CPU per case): the mu_s 0.3
# recording twinned with the same parameters, mu_s 0.6 and mu_r 0.005; prints each metric's
# difference, spread, u_c, k and verdict.
#   scripts/replicates-full.sh [BUILD_DIR] [REPLICATES]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
GRAINTWIN_TEST_REPLICATES="${2:-16}" "$build/tests/twin/test_twin_replicates" -d yes
