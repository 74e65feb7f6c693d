#!/usr/bin/env bash
# One-line set-up for a fresh Debian 12 machine:
#   bash cmake/setup.sh run    installs what is missing, builds, runs the main job
#   bash cmake/setup.sh test   installs what is missing, builds, runs the whole test suite, then
#                              the microcontroller build and its QEMU test (cmake/mcu-build.sh)
#                              and the fuzz harnesses for a bounded time (cmake/fuzz.sh)
# (Board builds for arm64/armhf: cmake/cross-build.sh, see docs/hardware.md.)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mode=${1:-}
case "$mode" in run|test) ;; *) echo "usage: bash cmake/setup.sh run|test" >&2; exit 2 ;; esac

source cmake/install-missing.sh
install_missing cmake/debian-packages.txt
if [[ "$mode" == test ]]; then install_missing cmake/debian-test-packages.txt; fi

cmake --preset release >/dev/null
if [[ "$mode" == run ]]; then
  # Only the programs the main job runs, so that its first result comes before the test suite's
  # ~480 test binaries would have been built.
  cmake --build --preset release -j "$(nproc)" --target driftless driftless-calibrate driftless-recv driftless-report
else
  cmake --build --preset release -j "$(nproc)"
fi
if [[ "$mode" == test ]]; then
  ctest --preset release  # set -e: what follows runs only when every test passed
  bash cmake/mcu-build.sh  # the Cortex-M4F images, their backends' tests and the image under QEMU
  exec bash cmake/fuzz.sh
else
  exec bash cmake/main-job.sh build
fi
