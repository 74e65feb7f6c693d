#!/usr/bin/env bash
# The Cortex-M4F images on a Debian 12 machine:
#   bash cmake/mcu-build.sh
# installs what is missing (the host build's packages, gcc-arm-none-eabi with newlib, qemu-system-arm),
# builds the host twin whose estimator computes in float (build-mcu-host: it makes the MAVLink
# generator and is what the image is compared with), builds the images (build-mcu/bin:
# driftless-m4f.elf for an STM32F405/407 board and driftless-m4f-sim.elf for QEMU, each with its
# .bin and .hex), runs the simulated-unit image under QEMU's mps2-an386 against the host twin's
# frames, boots the board image on QEMU's netduinoplus2, runs the backends against their register
# models, and exits non-zero on any failure. docs/mcu.md says what the images are and how to flash them.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

source cmake/install-missing.sh
install_missing cmake/debian-packages.txt
install_missing cmake/debian-mcu-packages.txt

cmake --preset mcu-host >/dev/null
cmake --build --preset mcu-host --target driftless_mavgen -j "$(nproc)"
cmake --preset mcu -DDRIFTLESS_MAVGEN="$here/build-mcu-host/bin/driftless_mavgen" >/dev/null
cmake --build --preset mcu -j "$(nproc)"
# Only what the tests need: the twin's driftless and driftless-recv come with the QEMU test.
cmake --build --preset mcu-host -j "$(nproc)" --target mcu_backend_tests mcu_qemu_image_tests
ctest --preset mcu-host
echo "mcu build: images in build-mcu/bin (driftless-m4f.elf for the board, driftless-m4f-sim.elf for QEMU; each with .bin, .hex); figures in docs/mcu.md"
