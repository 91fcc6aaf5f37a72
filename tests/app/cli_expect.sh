# Sourced by the CLI scripts of tests/app (bash SCRIPT GRAINTWIN SOURCE_DIR): $bin, $src, a
# scratch folder $work, and
#   refuses WHAT PATTERN CMD...  CMD must exit with code 2 and print a line matching the
#                                extended regex PATTERN (the option named, what was expected);
#   accepts WHAT CMD...          CMD must exit with code 0.
set -u
bin="$1"; src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $1"; cat "$work/log"; exit 1; }
refuses() {
  local what="$1" pattern="$2"
  shift 2
  "$@" > "$work/log" 2>&1
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$what: exit code $rc, expected 2"
  grep -Eq -- "$pattern" "$work/log" || fail "$what: no line matches \"$pattern\""
}
accepts() {
  local what="$1"
  shift
  "$@" > "$work/log" 2>&1 || fail "$what: exit code $?, expected 0"
}
