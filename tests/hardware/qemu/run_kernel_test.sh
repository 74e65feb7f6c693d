#!/usr/bin/env bash
# The `kernel` test: boots Debian's own kernel under qemu (TCG, no KVM needed) and runs the
# project's backend tests against real kernel drivers: i2c-stub behind i2c-dev, gpio-sim
# (built out of tree from linux-source at test time) behind libgpiod, and the MCP2221A
# emulator on /dev/uhid behind hidapi; then the firmware itself runs a session through the
# emulated bridge. The guest sees the host's root read-only over 9p and chroots into it, so
# the test binaries run unchanged. Packages are fetched with apt-get download and cached in
# the work folder; nothing is installed on the host and no kernel code is kept in the repo.
#
#   run_kernel_test.sh --work DIR --tests BIN --emulator BIN [--firmware BIN]
# Exit 0: all passed; 1: a failure; 77: skipped (qemu or packages unavailable), with the reason.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work="" tests="" emulator="" firmware=""
while (($#)); do
  case "$1" in
    --work) work=$2; shift 2 ;;
    --tests) tests=$2; shift 2 ;;
    --emulator) emulator=$2; shift 2 ;;
    --firmware) firmware=$2; shift 2 ;;
    *) echo "usage: $0 --work DIR --tests BIN --emulator BIN [--firmware BIN]" >&2; exit 2 ;;
  esac
done
[[ -n "$work" && -x "$tests" && -x "$emulator" ]] || { echo "kernel test: missing --work/--tests/--emulator" >&2; exit 2; }
work=$(realpath -m "$work"); tests=$(realpath "$tests"); emulator=$(realpath "$emulator")
[[ -n "$firmware" ]] && firmware=$(realpath -m "$firmware")
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
started=$SECONDS
log() { printf '[%3ds] %s\n' $((SECONDS - started)) "$*"; }

[[ $(uname -m) == x86_64 ]] || skip "the kernel test boots an amd64 Debian kernel; this host is $(uname -m)"
command -v qemu-system-x86_64 >/dev/null || skip "qemu-system-x86_64 not installed (apt-get install --no-install-recommends qemu-system-x86)"
# The initramfs has no libraries: only a static busybox will do (ldd fails on static binaries).
busybox=""
for candidate in "$(command -v busybox || true)" /bin/busybox /usr/bin/busybox; do
  [[ -x "$candidate" ]] && ! ldd "$candidate" >/dev/null 2>&1 && { busybox=$candidate; break; }
done
[[ -n "$busybox" ]] || skip "no static busybox (apt-get install busybox-static)"
for tool in apt-get apt-cache dpkg-deb make gcc xz; do
  command -v "$tool" >/dev/null || skip "$tool not available"
done

cache="$work/cache"
mkdir -p "$cache"
# --- Packages -----------------------------------------------------------------------------
image_pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/ {print $2; exit}')
[[ -n "$image_pkg" ]] || skip "apt-cache cannot resolve linux-image-amd64 (no Debian package lists: run apt-get update)"
flavour_abi=${image_pkg#linux-image-}      # 6.1.0-58-amd64
abi=${flavour_abi%-amd64}                  # 6.1.0-58
series=${abi%%.0-*}                        # 6.1
packages=("$image_pkg" "linux-headers-$flavour_abi" "linux-headers-$abi-common" "linux-kbuild-$series" "linux-source-$series")
missing=()
for p in "${packages[@]}"; do
  compgen -G "$cache/${p}_*.deb" >/dev/null || missing+=("$p")
done
if ((${#missing[@]})); then
  log "downloading ${missing[*]}"
  (cd "$cache" && apt-get download "${missing[@]}" >"$cache/download.log" 2>&1) ||
    skip "apt-get download failed (offline?): $(tail -n 2 "$cache/download.log" | tr '\n' ' ')"
fi
deb() { compgen -G "$cache/${1}_*.deb" | sort | tail -n 1; }
version_of() { dpkg-deb -f "$(deb "$1")" Version; }
[[ $(version_of "$image_pkg") == $(version_of "linux-source-$series") ]] ||
  log "note: linux-source-$series $(version_of "linux-source-$series") differs from the image $(version_of "$image_pkg")"

stamp="$cache/unpacked-$(version_of "$image_pkg")"
if [[ ! -e "$stamp" ]]; then
  log "unpacking kernel image and headers"
  rm -rf "$cache/root" && mkdir -p "$cache/root"
  for p in "$image_pkg" "linux-headers-$flavour_abi" "linux-headers-$abi-common" "linux-kbuild-$series"; do
    dpkg-deb -x "$(deb "$p")" "$cache/root" || fail "cannot unpack $p"
  done
  # The headers' Makefile includes the common tree by absolute /usr/src path.
  sed -i "s|/usr/src/|$cache/root/usr/src/|g" "$cache/root/usr/src/linux-headers-$flavour_abi/Makefile"
  touch "$stamp"
fi
root="$cache/root"
modules="$root/lib/modules/$flavour_abi"
vmlinuz="$root/boot/vmlinuz-$flavour_abi"
[[ -f "$vmlinuz" ]] || fail "no vmlinuz in $image_pkg"

# --- gpio-sim, out of tree -------------------------------------------------------------------
gpiosim="$work/gpio-sim"
src_stamp="$gpiosim/source-$(version_of "linux-source-$series")"
if [[ ! -e "$src_stamp" ]]; then
  log "extracting gpio-sim sources from linux-source-$series (streams the whole tarball once)"
  rm -rf "$gpiosim" && mkdir -p "$gpiosim/src"
  dpkg-deb --fsys-tarfile "$(deb "linux-source-$series")" |
    tar -xO "./usr/src/linux-source-$series.tar.xz" |
    tar -xJ -C "$gpiosim/src" --strip-components=1 \
      "linux-source-$series/drivers/gpio/gpio-sim.c" "linux-source-$series/drivers/gpio/gpiolib.h" \
      "linux-source-$series/kernel/irq/irq_sim.c" || fail "cannot extract gpio-sim sources"
  touch "$src_stamp"
fi
build="$gpiosim/build"
if [[ ! -f "$build/gpio-sim.ko" || ! -f "$build/irq_sim.ko" ]]; then
  log "building gpio-sim.ko and irq_sim.ko against linux-headers-$flavour_abi"
  rm -rf "$build" && mkdir -p "$build"
  cp "$gpiosim/src/drivers/gpio/gpio-sim.c" "$gpiosim/src/drivers/gpio/gpiolib.h" "$build/"
  # Debian builds neither IRQ_SIM nor gpio-sim. As a module irq_sim may only use exported
  # symbols (generic_handle_irq, not handle_simple_irq on a descriptor) and needs a licence tag.
  sed 's/handle_simple_irq(irq_to_desc(irqnum))/generic_handle_irq(irqnum)/' "$gpiosim/src/kernel/irq/irq_sim.c" >"$build/irq_sim.c"
  grep -q 'generic_handle_irq(irqnum)' "$build/irq_sim.c" || fail "irq_sim.c no longer has the expected handle_simple_irq call"
  printf '\n#include <linux/module.h>\nMODULE_LICENSE("GPL");\n' >>"$build/irq_sim.c"
  printf 'obj-m := irq_sim.o gpio-sim.o\n' >"$build/Kbuild"
  make -C "$root/usr/src/linux-headers-$flavour_abi" M="$build" modules >"$build/make.log" 2>&1 ||
    fail "building gpio-sim failed: $(tail -n 15 "$build/make.log")"
fi

# --- initramfs ----------------------------------------------------------------------------
declare -A ko_path=()
while IFS= read -r ko; do
  name=${ko##*/}; name=${name%.ko}; ko_path[${name//-/_}]=$ko
done < <(find "$modules/kernel" -name '*.ko')
ko_path[irq_sim]="$build/irq_sim.ko"
ko_path[gpio_sim]="$build/gpio-sim.ko"
declare -A loaded=()
order=()
add_module() {  # depth-first: dependencies before the module
  local name=${1//-/_}
  [[ -n "${loaded[$name]:-}" ]] && return 0
  local ko=${ko_path[$name]:-}
  [[ -n "$ko" ]] || { [[ -d "$modules/kernel" ]] && log "module $name is built in (no .ko)"; loaded[$name]=builtin; return 0; }
  loaded[$name]=1
  local deps
  deps=$(tr '\0' '\n' <"$ko" | sed -n 's/^depends=//p' | head -n 1)
  local d
  for d in ${deps//,/ }; do add_module "$d"; done
  order+=("$name")
}
for m in virtio_pci 9pnet_virtio 9p i2c_dev i2c_stub configfs irq_sim gpio_sim hid hid_generic uhid; do add_module "$m"; done

initrd_dir="$work/initramfs"
rm -rf "$initrd_dir" && mkdir -p "$initrd_dir"/{bin,dev,proc,sys,host,modules}
cp "$busybox" "$initrd_dir/bin/busybox"
: >"$initrd_dir/modules.order"
for name in "${order[@]}"; do
  cp "${ko_path[$name]}" "$initrd_dir/modules/$name.ko"
  params=""
  [[ $name == i2c_stub ]] && params="chip_addr=0x68,0x69,0x40"  # the two MPU6050s and the PCA9685
  echo "$name.ko $params" >>"$initrd_dir/modules.order"
done
results="$work/results"
rm -rf "$results" && mkdir -p "$results"
cat >"$results/guest.env" <<ENV
TESTS='$tests'
EMULATOR='$emulator'
FIRMWARE='$firmware'
RESULTS='$results'
ENV
tmp_tmpfs=1
for path in "$work" "$tests" "$emulator" "$firmware" "$here"; do
  [[ $path == /tmp/* ]] && tmp_tmpfs=0
done
sed "s|@RESULTS@|$results|g; s|@GUEST_SCRIPT@|$here/guest_tests.sh|g; s|@TMP_TMPFS@|$tmp_tmpfs|g" "$here/guest_init.sh" >"$initrd_dir/init"
chmod +x "$initrd_dir/init"
(cd "$initrd_dir" && find . | "$busybox" cpio -o -H newc 2>/dev/null | gzip -1 >"$work/initrd.gz") || fail "cannot build the initramfs"

# --- boot ---------------------------------------------------------------------------------
log "booting $image_pkg under qemu (modules: ${order[*]})"
timeout 400 qemu-system-x86_64 -nographic -no-reboot -accel tcg -cpu max -smp 2 -m 1024 -nic none \
  -kernel "$vmlinuz" -initrd "$work/initrd.gz" \
  -append "console=ttyS0 quiet loglevel=4 panic=-1" \
  -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap \
  -virtfs local,path="$results",mount_tag=results,security_model=none,multidevs=remap \
  >"$work/console.log" 2>&1
qemu_rc=$?
log "qemu exited ($qemu_rc)"
[[ -f "$results/guest.log" ]] && cat "$results/guest.log"
grep -q 'DRIFTLESS-GUEST-DONE' "$work/console.log" || fail "the guest did not finish: see $work/console.log; last lines: $(tail -n 20 "$work/console.log")"
[[ -f "$results/steps.txt" ]] || fail "the guest wrote no results"
echo "---- steps ----"
cat "$results/steps.txt"
if grep -qv ' PASS$' "$results/steps.txt"; then fail "a guest step failed"; fi
for step in i2c-stub gpio-sim mcp2221-uhid firmware-session; do
  grep -q "^$step PASS$" "$results/steps.txt" || fail "step $step did not run"
done
log "all kernel steps passed"
exit 0
