#!/usr/bin/env bash
# Smoke test of one tutorial: the checker accepts it and the solver runs 20 steps, writing a
# .pvd whose files all exist.
set -euo pipefail
solver=$1 checker=$2 tutorial=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cp -r "$tutorial/system" "$tutorial/constant" "$work/"
[ -d "$tutorial/lib" ] && cp -r "$tutorial/lib" "$work/"
"$checker" -case "$work"
"$solver" -case "$work" -maxSteps 20
name=$(basename "$work")
pvd="$work/VTK/$name.pvd"
test -s "$pvd"
grep -o 'file="[^"]*"' "$pvd" | cut -d'"' -f2 | while read -r f; do test -s "$work/VTK/$f"; done
test -s "$work/log.tfsphSolver"
echo "smoke test of $(basename "$tutorial") passed"
