#!/usr/bin/env bash
# twin's default --rigs-dir, resolved when the program starts (twin/.../rig_selection.h):
# PREFIX/share/graintwin/datasets/rigs beside an installed PREFIX/bin/graintwin when that folder
# exists, else the source tree's datasets/rigs; `twin --help` shows which.
source "$(dirname "$0")/cli_expect.sh"
mkdir -p "$work/prefix/bin"
cp "$bin" "$work/prefix/bin/graintwin"
default_of() { "$1" twin --help 2>&1 | sed -n 's/^ *--rigs-dir TEXT=\([^ ]*\).*/\1/p'; }

found=$(default_of "$work/prefix/bin/graintwin")
[ "$found" = "$src/datasets/rigs" ] ||
  fail "not installed: default --rigs-dir '$found', expected the source tree's $src/datasets/rigs"
mkdir -p "$work/prefix/share/graintwin/datasets/rigs"
found=$(default_of "$work/prefix/bin/graintwin")
[ "$found" = "$work/prefix/share/graintwin/datasets/rigs" ] ||
  fail "installed: default --rigs-dir '$found', expected $work/prefix/share/graintwin/datasets/rigs"
echo "default --rigs-dir: the installed share/graintwin/datasets/rigs, else the source tree's"
