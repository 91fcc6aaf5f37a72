#!/usr/bin/env bash
# A bundled synthetic recording is what this build's engine makes from the command in its
# README: the command is run again and every file but the README and the manifest (which holds
# the date) must come out the same: byte for byte, except that the numbers of truth.json may
# differ by 1e-9 relative (a summation order in the rigs' analysis changes their last bits; two
# runs whose bits diverged differ by far more). The twin of such a recording reproduces it
# (same parameters and seed), so when an engine change alters a run's bits the example must be
# made again, or the main job's report shows two runs' scatter instead.
#   example_current.sh GRAINTWIN_BINARY SOURCE_DIR EXAMPLE_NAME
set -u
bin="$1"; src="$2"; name="$3"
example="datasets/examples/$name"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command=$(grep -m1 -E "^    graintwin make-synthetic .* -o $example\$" "$src/$example/README.md") ||
  { echo "FAIL: $example/README.md has no 'graintwin make-synthetic ... -o $example' line"; exit 1; }
read -r -a words <<< "$command"
words[0]="$bin"
words[${#words[@]}-1]="$work/$name"
(cd "$src" && "${words[@]}") > "$work/log" 2>&1 ||
  { echo "FAIL: make-synthetic failed"; cat "$work/log"; exit 1; }
# Whether two JSON files written alike agree: the same lines, numbers within 1e-9 relative.
same_numbers() {
  awk -v other="$2" '
    function num(x) { return x ~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/ }
    function abs(x) { return x < 0 ? -x : x }
    {
      if ((getline b < other) <= 0) exit 1
      if ($0 == b) next
      n = split($0, u, /[][ ,:"]+/); m = split(b, v, /[][ ,:"]+/)
      if (n != m) exit 1
      for (k = 1; k <= n; ++k) {
        if (u[k] == v[k]) continue
        if (!num(u[k]) || !num(v[k])) exit 1
        scale = abs(u[k]) > abs(v[k]) ? abs(u[k]) : abs(v[k])
        if (abs(u[k] - v[k]) > 1e-9 * scale) exit 1
      }
    }
    END { if ((getline b < other) > 0) exit 1 }' "$1"
}
stale=0
for f in $(cd "$src/$example" && find . -type f ! -name README.md ! -name manifest.toml | sort); do
  if [ "${f##*/}" = truth.json ]; then
    same_numbers "$src/$example/$f" "$work/$name/$f" && continue
  else
    cmp -s "$src/$example/$f" "$work/$name/$f" && continue
  fi
  echo "differs: $example/${f#./}"
  stale=1
done
missing=$(cd "$work/$name" && find . -type f | sort | while read -r f; do
  [ -e "$src/$example/$f" ] || echo "$f"; done)
[ -z "$missing" ] || { echo "not bundled: $missing"; stale=1; }
if [ "$stale" -ne 0 ]; then
  [ -f "$work/$name/truth.json" ] && diff "$src/$example/truth.json" "$work/$name/truth.json" | head -20
  echo "FAIL: $example was made by another engine build. Make it again with its README's"
  echo "command (from the source folder, after moving the old folder away) and update the"
  echo "figures quoted for it in docs/twin.md."
  exit 1
fi
echo "ok: $example is what this build makes from its README's command"
