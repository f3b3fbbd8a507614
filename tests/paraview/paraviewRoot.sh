#!/usr/bin/env bash
# paraviewRoot.sh [ROOT]: makes (once) a minimal Debian 12 root with Debian's ParaView client
# (paraview, python3-paraview: ParaView 5.11 with its bundled VTK 9.2 and the system expat) and
# xvfb for pvbatch's rendering, and prints its path. They cannot be installed beside
# libvtk9-dev (python3-paraview conflicts with python3-vtk9), hence the separate root.
# The root is cached (default /var/cache/tfsph/paraview-root, or $TFSPH_PARAVIEW_ROOT): it is
# built in a temporary directory beside it and renamed only when complete, so an interrupted
# build is never taken for a cache. Needs root (debootstrap, chroot, mount); installs
# debootstrap on the host when it is missing.
set -euo pipefail
root=${1:-${TFSPH_PARAVIEW_ROOT:-/var/cache/tfsph/paraview-root}}
mirror=${TFSPH_DEBIAN_MIRROR:-http://deb.debian.org/debian}
packages="paraview python3-paraview xvfb xauth"

if [ -f "$root/.tfsph-paraview-root" ]; then
    echo "$root"
    exit 0
fi
[ "$(id -u)" -eq 0 ] || { echo "paraviewRoot.sh: needs root (debootstrap, chroot)" >&2; exit 1; }
mkdir -p "$(dirname "$root")"
# One builder at a time: a second caller waits, then finds the cache.
exec 9> "$root.lock"
flock 9
if [ -f "$root/.tfsph-paraview-root" ]; then
    echo "$root"
    exit 0
fi
if ! command -v debootstrap > /dev/null; then
    echo "paraviewRoot.sh: installing debootstrap on the host" >&2
    DEBIAN_FRONTEND=noninteractive apt-get update -qq >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap >&2
fi
tmp="$root.partial.$$"
rm -rf "$root".partial.*
mounted=()
cleanup() {
    for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2> /dev/null || true; done
    # Never delete through a mount that is still there.
    if grep -q " $tmp/" /proc/mounts; then
        echo "paraviewRoot.sh: $tmp still has mounts; not deleted" >&2
    else
        rm -rf "$tmp"
    fi
}
trap cleanup EXIT
echo "paraviewRoot.sh: debootstrap bookworm into $tmp (several minutes, once)" >&2
debootstrap --variant=minbase bookworm "$tmp" "$mirror" > "$tmp.log" 2>&1 \
    || { tail -20 "$tmp.log" >&2; echo "paraviewRoot.sh: debootstrap failed (log: $tmp.log)" >&2; exit 1; }
cp /etc/resolv.conf "$tmp/etc/resolv.conf"
mount -t proc proc "$tmp/proc" && mounted+=("$tmp/proc")
echo "paraviewRoot.sh: installing $packages in the root" >&2
chroot "$tmp" env DEBIAN_FRONTEND=noninteractive apt-get update -qq >&2
chroot "$tmp" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    $packages >> "$tmp.log" 2>&1 \
    || { tail -20 "$tmp.log" >&2; echo "paraviewRoot.sh: apt-get install failed (log: $tmp.log)" >&2; exit 1; }
chroot "$tmp" apt-get clean
chroot "$tmp" dpkg-query -W paraview python3-paraview libexpat1 > "$tmp/.tfsph-paraview-root"
umount "$tmp/proc" && mounted=()
rm -f "$tmp.log"
mv "$tmp" "$root"
trap - EXIT
echo "$root"
