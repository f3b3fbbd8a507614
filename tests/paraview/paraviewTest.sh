#!/usr/bin/env bash
# Opens the output of the tutorials with Debian 12's own ParaView (5.11, in the cached root of
# paraviewRoot.sh) through pvbatch and checkOutput.py: every time step read, points > 0 in
# every block, every array present by name, one rendered frame.
#   paraviewTest.sh SOLVER SOURCE_DIR WORK FORMAT EXPECT TUTORIAL...
#     FORMAT  the cases' vtkFormat (binary, appended)
#     EXPECT  readable: every check passes; unreadable: ParaView fails on this output (the
#             reason `binary` is the default; if it starts to pass, docs/caseReference.md's
#             note on `appended` is out of date)
# Runs only when asked (TFSPH_PARAVIEW=1, set by ./Alltest --paraview); else it reports
# itself skipped (exit 77). Needs root (chroot, mount); every mount is undone on exit.
set -euo pipefail
solver=$1 source=$2 work=$3 format=$4 expect=$5
shift 5
if [ "${TFSPH_PARAVIEW:-}" != 1 ]; then
    echo "skipped: run with ./Alltest --paraview (TFSPH_PARAVIEW=1)"
    exit 77
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$("$here/paraviewRoot.sh")
echo "ParaView root: $root ($(tr '\n' ' ' < "$root/.tfsph-paraview-root"))"

mntname=tfsph.$$ # the work directory's mount point in the root: /mnt/$mntname
rm -rf "$work" && mkdir -p "$work/cases"
cases=()
for t in "$@"; do
    c=$work/cases/$t
    mkdir -p "$c"
    cp -r "$source/tutorials/$t/system" "$source/tutorials/$t/constant" "$c/"
    sed -i '/^vtkFormat:/d' "$c/system/controlDict"
    echo "vtkFormat: $format" >> "$c/system/controlDict"
    run=$solver
    if [ -f "$source/tutorials/$t/src/CMakeLists.txt" ]; then
        # a plugin tutorial (pluginEOS): its library, built against the build tree installed
        build=$(cd "$(dirname "$solver")/.." && pwd)
        [ -d "$work/prefix" ] || cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
        cmake -S "$source/tutorials/$t/src" -B "$work/plugin.$t" -G Ninja \
            -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/plugin.$t.log"
        cmake --build "$work/plugin.$t" >> "$work/plugin.$t.log"
        mkdir -p "$c/lib" && cp "$work/plugin.$t"/*.so "$c/lib/"
        run=$work/prefix/bin/tfsphSolver
    fi
    "$run" -case "$c" -maxSteps "${TFSPH_PARAVIEW_STEPS:-10}" > "$c/solver.log" 2>&1 \
        || { tail -20 "$c/solver.log" >&2; echo "$t: tfsphSolver failed" >&2; exit 1; }
    cases+=("/mnt/$mntname/cases/$t")
done
cp "$here/checkOutput.py" "$work/"

# The root is used read-only but for these mounts; CTest runs one such test at a time
# (RESOURCE_LOCK paraviewRoot).
mnt=$root/mnt/$mntname
mkdir -p "$mnt"
mounted=()
cleanup() {
    for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
        umount "${mounted[i]}" 2> /dev/null || umount -l "${mounted[i]}" 2> /dev/null || true
    done
    rmdir "$mnt" 2> /dev/null || true
}
trap cleanup EXIT
mount --bind "$work" "$mnt" && mounted+=("$mnt")
if ! mountpoint -q "$root/proc"; then mount -t proc proc "$root/proc" && mounted+=("$root/proc"); fi
if ! mountpoint -q "$root/dev"; then mount --bind /dev "$root/dev" && mounted+=("$root/dev"); fi
# pvbatch renders through an X server: Xvfb, on a free display (-a). A second try covers an
# Xvfb that did not start (a display freed a moment ago); the log says so.
pvrc=0
for try in 1 2; do
    pvrc=0
    chroot "$root" env -i PATH=/usr/bin:/bin HOME=/tmp LANG=C.UTF-8 \
        xvfb-run -a -s "-screen 0 1024x768x24" \
        pvbatch "/mnt/$mntname/checkOutput.py" "/mnt/$mntname/result.txt" "${cases[@]}" \
        >> "$work/pvbatch.log" 2>&1 || pvrc=$?
    [ -f "$work/result.txt" ] && break
    echo "pvbatch exited $pvrc without a result (try $try)" >> "$work/pvbatch.log"
    sleep 2
done
cat "$work/pvbatch.log"
test -f "$work/result.txt" || { echo "pvbatch wrote no result (exit $pvrc)" >&2; exit 1; }
verdict=$(tail -1 "$work/result.txt")
echo "ParaView checks ($format output): $verdict"
case $expect in
    readable) [ "$verdict" = PASS ] ;;
    unreadable)
        if [ "$verdict" = PASS ]; then
            echo "Debian's ParaView now reads vtkFormat: $format: update docs/caseReference.md" >&2
            exit 1
        fi
        grep -q "Error parsing XML" "$work/pvbatch.log" # the reported symptom
        echo "as expected, Debian's ParaView cannot read vtkFormat: $format"
        ;;
    *) echo "EXPECT must be readable or unreadable" >&2; exit 2 ;;
esac
