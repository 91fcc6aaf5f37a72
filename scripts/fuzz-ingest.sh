#!/usr/bin/env bash
# Builds the ingest libFuzzer targets with clang (address + undefined-behaviour sanitizers over
# the whole tree) in build-fuzz/ and runs each for a bounded time. Fails on any crash, hang,
# leak or sanitizer report. Usage: scripts/fuzz-ingest.sh [SECONDS_PER_TARGET] (default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
clang_c="$(command -v clang-14 || command -v clang)"
clang_cxx="$(command -v clang++-14 || command -v clang++)"
sanitize="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DGRAINTWIN_FUZZ=ON -DGRAINTWIN_BUILD_TESTS=OFF \
  -DCMAKE_C_COMPILER="$clang_c" -DCMAKE_CXX_COMPILER="$clang_cxx" \
  -DCMAKE_C_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS="$sanitize" > build-fuzz-configure.log 2>&1 \
  || { cat build-fuzz-configure.log; exit 1; }
rm -f build-fuzz-configure.log
cmake --build build-fuzz -j "${JOBS:-1}" --target fuzz_ingest_csv fuzz_ingest_manifest

# Seed corpora: the example datasets and a few dialects.
corpus=build-fuzz/corpus
mkdir -p "$corpus/csv" "$corpus/manifest"
for m in datasets/examples/*/manifest.toml; do cp "$m" "$corpus/manifest/$(basename "$(dirname "$m")").toml"; done
{ printf '\x80'; head -c 3000 datasets/examples/hopper-synthetic/loadcell.csv; } > "$corpus/csv/hopper"
printf '\x00time (s),force (N)\n0,1\n0.001,2\n0.002,nan\n0.002,3\n' > "$corpus/csv/comma"
printf '\x11"Zeit [s]";"Masse [g]"\r\n0,000;12,5\r\n# c\r\n0,001;"13,25"\r\n' > "$corpus/csv/semicolon"
printf '\x00Timestamp\tLoad (kN)\n2026-03-01T12:00:00.000Z\t1\n2026-03-01T12:00:00.001+01:00\t2\n' > "$corpus/csv/iso"

status=0
for target in csv manifest; do
  echo "fuzz-ingest: running fuzz_ingest_$target for ${seconds} s"
  mkdir -p "build-fuzz/artifacts-$target"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "build-fuzz/ingest/fuzz_ingest_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=8192 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts-$target/" \
      "$corpus/$target" > "build-fuzz/fuzz-$target.log" 2>&1; then
    echo "fuzz-ingest: fuzz_ingest_$target FAILED; last lines of build-fuzz/fuzz-$target.log:"
    tail -40 "build-fuzz/fuzz-$target.log"
    status=1
  else
    grep -E "stat::number_of_executed_units|Done" "build-fuzz/fuzz-$target.log" | tail -2
  fi
done
exit $status
