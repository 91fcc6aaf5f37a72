#!/usr/bin/env bash
# graintwin twin over a folder of recordings: the bundled slump example as a folder, the same
# recording as an ingested .h5 record, and a broken manifest. Expects one report per good
# recording, index.html linking both, the same metrics from the folder and the record, the
# broken one refused with its file and key, and exit code 2.
set -u
bin="$1"; src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/in/broken"
cp -r "$src/datasets/examples/slump-small-synthetic" "$work/in/a"
"$bin" ingest "$work/in/a" -o "$work/in/b.h5" --quiet || { echo "ingest failed"; exit 1; }
printf 'schema_version = 1\n' > "$work/in/broken/manifest.toml"
# One replicate each: the folder and the record are compared here, not the seeds.
"$bin" twin "$work/in" --threads 1 --replicates 1 -o "$work/out" > "$work/stdout" 2> "$work/stderr"
rc=$?
fail() { echo "FAIL: $1"; echo "--- stdout"; cat "$work/stdout"; echo "--- stderr"; cat "$work/stderr"; exit 1; }
[ "$rc" -eq 2 ] || fail "exit code $rc, expected 2 (one recording refused)"
for r in a b; do
  [ -s "$work/out/$r/report.html" ] || fail "no $r/report.html"
  [ -s "$work/out/$r/metrics.json" ] || fail "no $r/metrics.json"
  [ -s "$work/out/$r/figures/pair_00.png" ] || fail "no $r/figures/pair_00.png"
  grep -q "href='$r/report.html'" "$work/out/index.html" || fail "index.html does not link $r"
done
grep -q "manifest.toml:1:1: 'experiment': required key is missing" "$work/stderr" ||
  fail "the broken manifest is not refused with its file, line and key"
# The folder and its record give the same comparison (same frames, background, simulation).
m=$(grep -E "^  (profile_rmse_mm|angle_(left|right)_difference_deg) = " "$work/stdout")
[ "$(echo "$m" | wc -l)" -eq 6 ] || fail "expected 3 metrics for each of 2 reports"
a=$(echo "$m" | head -3); b=$(echo "$m" | tail -3)
[ "$a" == "$b" ] || fail "folder and record differ: $a / $b"
echo "ok: 2 reports, index.html, broken manifest refused, folder == record"
