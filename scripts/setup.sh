#!/usr/bin/env bash
# Installs every Debian package that graintwin's build, tests and examples need.
# Idempotent and non-interactive; run as root (or with sudo) on Debian 12.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libopencv-dev libopencv-contrib-dev   # vision (contrib: ArUco)
  libeigen3-dev                         # clump inertia, camera geometry
  libhdf5-dev hdf5-tools                # records and results (C API; h5dump for inspection)
  libcsv-dev                            # load-cell CSV
  catch2                                # tests (2.13)
  libtomlplusplus-dev                   # configs
  nlohmann-json3-dev                    # summary.json, metrics.json
  libcli11-dev                          # command line
  python3-h5py python3-numpy            # documented Python reading of records (tests)
  clang-14 libclang-rt-14-dev           # libFuzzer targets (scripts/fuzz-ingest.sh)
  chromium                              # headless rendering test of the compare report
  libopenmpi-dev openmpi-bin            # graintwin calibrate --mpi (mpirun)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
