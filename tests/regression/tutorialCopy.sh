#!/usr/bin/env bash
# A tutorial copied out of the tree runs from the installed package alone, as a user runs it:
#   tutorialCopy.sh install BUILD PREFIX
#       installs the build tree into PREFIX (cmake --install), as a user's package
#   tutorialCopy.sh run PREFIX TUTORIAL WORK [STEPS]
#       copies TUTORIAL into WORK (cp -r, as OpenFOAM users do), then runs its own Allrun in a
#       clean environment (env -i: no build tree, no source tree on any path) after sourcing
#       PREFIX/share/tfsph/etc/tfsphSetup.sh, at a reduced size (TFSPH_MAX_STEPS=STEPS, default
#       20) with TFSPH_ACCEPTANCE=informative: the acceptance cannot pass at 20 steps, but the
#       whole post-processing runs and must write its plot and its verdict.
set -euo pipefail
mode=$1
shift
case $mode in
    install)
        build=$1 prefix=$2
        rm -rf "$prefix" && mkdir -p "$(dirname "$prefix")"
        cmake --install "$build" --prefix "$prefix" > "$prefix.install.log"
        for f in etc/tfsphSetup.sh etc/RunFunctions etc/tfsphInstallDirs.sh python/tfsphCase.py \
            python/surgeFrontPlot.py python/scourPlot.py data/damBreak_MartinMoyce1952_n2.csv tutorials/damBreak2D/Allrun; do
            test -f "$prefix/share/tfsph/$f" || { echo "not installed: share/tfsph/$f" >&2; exit 1; }
        done
        echo "installed into $prefix"
        ;;
    run)
        prefix=$1 tutorial=$2 work=$3 steps=${4:-20}
        test -f "$prefix/share/tfsph/etc/tfsphSetup.sh" || { echo "no install in $prefix" >&2; exit 1; }
        name=$(basename "$tutorial")
        rm -rf "$work" && mkdir -p "$work"
        cp -r "$tutorial" "$work/"
        case=$work/$name
        (cd "$case" && ./Allclean > /dev/null 2>&1 || true) # a source tree that was run in
        # Without the environment, the Allrun says what to source.
        if env -i PATH=/usr/bin:/bin HOME="$work" "$case/Allrun" > "$work/noEnv.log" 2>&1; then
            echo "$name: Allrun ran without the tfsph environment" >&2; exit 1
        fi
        grep -q "share/tfsph/etc/tfsphSetup.sh" "$work/noEnv.log" || { cat "$work/noEnv.log" >&2; exit 1; }
        # Only the installed prefix: a clean environment, the system's PATH.
        rc=0
        env -i PATH=/usr/local/bin:/usr/bin:/bin HOME="$work" LANG=C.UTF-8 OMP_NUM_THREADS=1 \
            TFSPH_MAX_STEPS="$steps" TFSPH_ACCEPTANCE=informative MPLBACKEND=Agg \
            bash -c 'set -euo pipefail
                source "$1/share/tfsph/etc/tfsphSetup.sh"
                solver=$(command -v tfsphSolver)
                [ "$solver" = "$1/bin/tfsphSolver" ] || { echo "tfsphSolver is $solver" >&2; exit 1; }
                cd "$2" && ./Allrun' _ "$prefix" "$case" > "$work/Allrun.log" 2>&1 || rc=$?
        if [ $rc -ne 0 ]; then
            tail -40 "$work/Allrun.log" >&2
            echo "$name: the copy's Allrun exited $rc (log: $work/Allrun.log)" >&2
            exit 1
        fi
        fail() {
            tail -40 "$work/Allrun.log" >&2
            echo "$name: $* (log: $work/Allrun.log)" >&2
            exit 1
        }
        ! grep -q "Traceback\|Error:\|No such file\|not found on PATH\|cannot open" "$work/Allrun.log" \
            || fail "an error in the log"
        test -s "$case/log.tfsphSolver" || fail "no log.tfsphSolver"
        test -s "$case/VTK/$name.pvd" || fail "no VTK/$name.pvd"
        case $name in
            pluginEOS)
                grep -q "Loaded plugin morrisEOS" "$case/log.tfsphSolver" || fail "plugin not loaded"
                ;;
            pluginDrag)
                grep -q "Loaded plugin kozenyCarmanDrag" "$case/log.tfsphSolver" ||
                    fail "plugin not loaded"
                ;;
            *)
                grep -Eq "PASS|FAIL" "$case/log.plot" || fail "no verdict in log.plot"
                ls "$case"/postProcessing/*.png > /dev/null 2>&1 || fail "no plot in postProcessing/"
                ;;
        esac
        echo "$name: copied to $work, its Allrun ran from $prefix alone ($steps steps per run)"
        ;;
    *)
        echo "usage: tutorialCopy.sh install BUILD PREFIX | run PREFIX TUTORIAL WORK [STEPS]" >&2
        exit 2
        ;;
esac
