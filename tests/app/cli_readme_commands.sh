#!/usr/bin/env bash
# Every subcommand `graintwin --help` lists has a line in README.md's command list
# ("    graintwin NAME ..."), so that the README never lacks a command (cor-search did).
source "$(dirname "$0")/cli_expect.sh"
"$bin" --help > "$work/help" 2>&1 || fail "graintwin --help: exit code $?"
# CLI11 lists them under "SUBCOMMANDS:" (or "Subcommands:"), one "  NAME   description" a line.
commands=$(awk 'tolower($0) ~ /^subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1}' \
  "$work/help")
[ -n "$commands" ] || { cp "$work/help" "$work/log"; fail "no subcommands found in --help"; }
count=0
for c in $commands; do
  grep -Eq "^    graintwin $c( |$)" "$src/README.md" ||
    { cp "$work/help" "$work/log"; fail "README.md's command list lacks 'graintwin $c'"; }
  count=$((count + 1))
done
[ "$count" -ge 9 ] || { cp "$work/help" "$work/log"; fail "only $count subcommands in --help"; }
echo "README.md lists all $count subcommands of graintwin --help"
