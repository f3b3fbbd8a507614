# Shared set-up for ./Allrun and ./Alltest (sourced): installs the Debian 12 packages tfsph
# needs when they are missing, then configures and builds (Release) when anything changed.

TFSPH_TOP=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
TFSPH_BUILD=${TFSPH_BUILD:-$TFSPH_TOP/build}
TFSPH_PACKAGES="g++ cmake ninja-build pkg-config libeigen3-dev libyaml-cpp-dev libvtk9-dev \
libfmt-dev libgtest-dev libcli11-dev python3 python3-matplotlib python3-numpy"
# ./Alltest --fuzz: clang and its runtime libraries (libFuzzer, ASan, UBSan).
TFSPH_FUZZ_PACKAGES="clang libclang-rt-14-dev"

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
    export PATH="$TFSPH_BUILD/applications:$PATH"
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

# OpenMP threads sleep at barriers instead of spinning: on a shared machine a spinning thread
# takes the core another process (or thread) needs; docs/benchmarks.md measured 2 spinning
# threads 5-25x slower than 1 thread on a loaded 2-core machine, passive ones as fast or faster.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
