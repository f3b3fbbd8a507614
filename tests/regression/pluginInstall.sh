#!/usr/bin/env bash
# Builds the example plugin (tutorials/pluginEOS) against tfsph installed from the build tree
# with `cmake --install`, then runs a case that selects its EOS with the installed solver.
set -euo pipefail
build=$1 example=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/tfsph/tfsphConfig.cmake"
cmake -S "$example/src" -B "$work/pluginBuild" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/pluginBuild" > "$work/build.log"
mkdir -p "$work/case/lib"
cp -r "$example/system" "$example/constant" "$work/case/"
cp "$work/pluginBuild/libmorrisEOS.so" "$work/case/lib/"
"$work/prefix/bin/tfsphSolver" -case "$work/case" -listModels eos | tee "$work/models.txt"
grep -q "MorrisQuasiIncompressible.*$work/case/lib/libmorrisEOS.so" "$work/models.txt"
"$work/prefix/bin/tfsphSolver" -case "$work/case" -maxSteps 30
grep -q "Loaded plugin morrisEOS" "$work/case/log.tfsphSolver"
grep -q "eos MorrisQuasiIncompressible" "$work/case/log.tfsphSolver"
# Without the library the name is unknown, and the error lists the valid ones.
sed -i 's/^libs:.*/libs: []/' "$work/case/system/controlDict"
if "$work/prefix/bin/tfsphSolver" -case "$work/case" -maxSteps 1 2> "$work/err.txt"; then
    echo "expected a failure without the plugin" >&2; exit 1
fi
grep -q "unknown eos 'MorrisQuasiIncompressible'" "$work/err.txt"
grep -q "valid names: Tait, linear" "$work/err.txt"
echo "plugin built against the installed package and selected by name"
