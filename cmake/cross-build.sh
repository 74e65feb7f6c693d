#!/usr/bin/env bash
# A board build on a Debian 12 machine:
#   bash cmake/cross-build.sh arm64|armhf
# adds the architecture to dpkg if needed, installs what is missing (the cross compiler,
# qemu-user, the board's multiarch -dev packages), builds the preset, runs its unit tests under
# qemu-user and makes build-<arch>/driftless_<version>_<arch>.deb.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
arch=${1:-}
case "$arch" in
  arm64) triplet=aarch64-linux-gnu; qemu=qemu-aarch64 ;;
  armhf) triplet=arm-linux-gnueabihf; qemu=qemu-arm ;;
  *) echo "usage: bash cmake/cross-build.sh arm64|armhf" >&2; exit 2 ;;
esac

source cmake/install-missing.sh
if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
  echo "setup: adding the $arch architecture to dpkg (multiarch)"
  as_root dpkg --add-architecture "$arch"
fi
install_missing cmake/debian-packages.txt
install_missing <(printf '%s\n' "g++-$triplet" "qemu-user $qemu")
install_missing cmake/debian-cross-packages.txt ":$arch"

cmake --preset "$arch" >/dev/null
cmake --build --preset "$arch" -j "$(nproc)"
ctest --preset "$arch"
cd "build-$arch"
cpack -G DEB
