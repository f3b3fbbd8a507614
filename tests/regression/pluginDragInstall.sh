#!/usr/bin/env bash
# Builds the example drag-law plugin (tutorials/pluginDrag) against tfsph installed from the
# build tree with `cmake --install`, then runs the mixture case that selects it with the
# installed solver: the plugin's C_d (Kozeny-Carman at the grain size of k = 1e-3 m/s) keeps
# the saturated column at rest as Darcy's does.
set -euo pipefail
build=$1 example=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/include/tfsph/models/drag/DragLaw.h"
cmake -S "$example/src" -B "$work/pluginBuild" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/pluginBuild" > "$work/build.log"
mkdir -p "$work/case/lib"
cp -r "$example/system" "$example/constant" "$work/case/"
cp "$work/pluginBuild/libkozenyCarmanDrag.so" "$work/case/lib/"
"$work/prefix/bin/tfsphSolver" -case "$work/case" -listModels drag | tee "$work/models.txt"
grep -q "KozenyCarman.*$work/case/lib/libkozenyCarmanDrag.so" "$work/models.txt"
grep -q "Darcy.*built-in" "$work/models.txt"
"$work/prefix/bin/tfsphSolver" -case "$work/case" -maxSteps 300
grep -q "Loaded plugin kozenyCarmanDrag" "$work/case/log.tfsphSolver"
grep -q "drag KozenyCarman (grain diameter 0.00032 m" "$work/case/log.tfsphSolver"
grep -q "k = 0.000992 m/s at phi_l = 0.4" "$work/case/log.tfsphSolver"
# Without the library the name is unknown, and the error lists the valid ones.
sed -i 's/^libs:.*/libs: []/' "$work/case/system/controlDict"
if "$work/prefix/bin/tfsphSolver" -case "$work/case" -maxSteps 1 2> "$work/err.txt"; then
    echo "expected a failure without the plugin" >&2; exit 1
fi
grep -q "unknown drag 'KozenyCarman'" "$work/err.txt"
grep -q "valid names: Darcy" "$work/err.txt"
echo "drag-law plugin built against the installed package and selected by name"
