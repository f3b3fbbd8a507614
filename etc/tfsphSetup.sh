# The tfsph environment, sourced as OpenFOAM's etc/bashrc is: `source etc/tfsphSetup.sh` in the
# source tree, or `source <prefix>/share/tfsph/etc/tfsphSetup.sh` of an installed tfsph. It
# exports what a case's Allrun needs, wherever the case was copied to:
#   TFSPH_BIN            the applications (prepended to PATH)
#   TFSPH_PYTHON         the tutorials' Python helpers (prepended to PYTHONPATH)
#   TFSPH_DATA           the reference data (Martin & Moyce, Bui et al., ...) with their sources
#   TFSPH_TUTORIALS      the tutorials, to copy from (cp -r "$TFSPH_TUTORIALS/damBreak2D" ~/run/)
#   TFSPH_RUN_FUNCTIONS  the shell helpers a case's Allrun sources (etc/RunFunctions)
#   TFSPH_PREFIX         the installed prefix (installed tfsph only: plugins build against it)
# In the source tree it also defines the functions ./Allrun and ./Alltest use: they install the
# Debian 12 packages tfsph needs when they are missing, then configure and build (Release)
# when anything changed.

TFSPH_ETC_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
TFSPH_LAYOUT=source
if [ -f "$TFSPH_ETC_DIR/tfsphInstallDirs.sh" ]; then
    # installed: <prefix>/share/tfsph/etc/tfsphSetup.sh
    TFSPH_LAYOUT=installed
    source "$TFSPH_ETC_DIR/tfsphInstallDirs.sh"
    export TFSPH_PREFIX=$(cd "$TFSPH_ETC_DIR/../../.." && pwd)
    export TFSPH_BIN="$TFSPH_PREFIX/$TFSPH_INSTALL_BINDIR"
    export TFSPH_PYTHON="$TFSPH_PREFIX/$TFSPH_INSTALL_DATADIR/tfsph/python"
    export TFSPH_DATA="$TFSPH_PREFIX/$TFSPH_INSTALL_DATADIR/tfsph/data"
    export TFSPH_TUTORIALS="$TFSPH_PREFIX/$TFSPH_INSTALL_DATADIR/tfsph/tutorials"
else
    # source tree: <top>/etc/tfsphSetup.sh, applications in $TFSPH_BUILD (default <top>/build)
    TFSPH_TOP=$(cd "$TFSPH_ETC_DIR/.." && pwd)
    TFSPH_BUILD=${TFSPH_BUILD:-$TFSPH_TOP/build}
    export TFSPH_BUILD
    export TFSPH_BIN="$TFSPH_BUILD/applications"
    export TFSPH_PYTHON="$TFSPH_TOP/tutorials/common"
    export TFSPH_DATA="$TFSPH_TOP/tests/data"
    export TFSPH_TUTORIALS="$TFSPH_TOP/tutorials"
fi
export TFSPH_RUN_FUNCTIONS="$TFSPH_ETC_DIR/RunFunctions"
case ":${PATH:-}:" in
    *":$TFSPH_BIN:"*) ;;
    *) export PATH="$TFSPH_BIN${PATH:+:$PATH}" ;;
esac
case ":${PYTHONPATH:-}:" in
    *":$TFSPH_PYTHON:"*) ;;
    *) export PYTHONPATH="$TFSPH_PYTHON${PYTHONPATH:+:$PYTHONPATH}" ;;
esac

# OpenMP threads sleep at barriers instead of spinning: on a shared machine a spinning thread
# takes the core another process (or thread) needs; docs/benchmarks.md measured 2 spinning
# threads 5-25x slower than 1 thread on a loaded 2-core machine, passive ones as fast or faster.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}

# What follows builds tfsph: the source tree only.
if [ "$TFSPH_LAYOUT" = installed ]; then
    return 0
fi

TFSPH_PACKAGES="g++ cmake ninja-build pkg-config libeigen3-dev libyaml-cpp-dev libvtk9-dev \
libfmt-dev libgtest-dev libcli11-dev python3 python3-matplotlib python3-numpy"
# ./Alltest --fuzz: clang and its runtime libraries (libFuzzer, ASan, UBSan).
TFSPH_FUZZ_PACKAGES="clang libclang-rt-14-dev"
# ./Alltest --paraview: debootstrap, which makes the Debian root holding ParaView (tests/paraview).
TFSPH_PARAVIEW_PACKAGES="debootstrap"

# tfsph_install_packages [extra packages]
tfsph_install_packages() {
    local missing=()
    for p in $TFSPH_PACKAGES "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "tfsph: installing missing Debian packages: ${missing[*]}"
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null || { echo "tfsph: run as root (or install: ${missing[*]})" >&2; return 1; }
        sudo=sudo
    fi
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

tfsph_build() {
    if [ ! -f "$TFSPH_BUILD/build.ninja" ]; then
        cmake -S "$TFSPH_TOP" -B "$TFSPH_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
    fi
    cmake --build "$TFSPH_BUILD" --parallel "$(nproc)"
}

# tfsph_build_preset PRESET [targets]: configures build-PRESET from CMakePresets.json when
# needed and builds the targets (all when none are named).
tfsph_build_preset() {
    local preset=$1 dir="$TFSPH_TOP/build-$1"
    shift
    if [ ! -f "$dir/build.ninja" ]; then
        (cd "$TFSPH_TOP" && cmake --preset "$preset")
    fi
    local targets=()
    for t in "$@"; do targets+=(--target "$t"); done
    cmake --build "$dir" --parallel "$(nproc)" "${targets[@]}"
}
