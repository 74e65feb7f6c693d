#!/bin/sh
# Runs inside the qemu guest, chrooted into the host's root: sets up gpio-sim, starts the
# MCP2221A emulator, runs the backend tests and a short firmware session. One line per step
# in $RESULTS/steps.txt: "<step> PASS" or "<step> FAIL <why>".
results=$1
. "$results/guest.env"
steps="$results/steps.txt"
: >"$steps"
record() { echo "$1 $2" >>"$steps"; echo "== $1: $2"; }
export GTEST_COLOR=no
# Scratch files go to the results share: the host's root is read-only in here, and a tmpfs over
# /tmp would hide a build folder that lives under /tmp.
scratch="$results/scratch"
mkdir -p "$scratch" || exit 1
export TMPDIR="$scratch"
cd "$scratch" || exit 1

echo "kernel $(uname -r); i2c adapters:"
for a in /sys/bus/i2c/devices/i2c-*; do echo "  $(basename "$a"): $(cat "$a/name")"; done

# --- i2c-dev on i2c-stub (SMBus path) -----------------------------------------------------------
if "$TESTS" --gtest_filter='KernelI2cStub.*'; then record i2c-stub PASS; else record i2c-stub "FAIL gtest"; fi

# --- libgpiod on gpio-sim -------------------------------------------------------------------------
sim=/sys/kernel/config/gpio-sim/driftless
if mkdir "$sim" && mkdir "$sim/bank0" && echo driftless-sim >"$sim/bank0/label" && echo 4 >"$sim/bank0/num_lines" &&
   mkdir "$sim/bank0/line0" && echo INT1 >"$sim/bank0/line0/name" &&
   mkdir "$sim/bank0/line1" && echo INT2 >"$sim/bank0/line1/name" && echo 1 >"$sim/live"; then
  DRIFTLESS_GPIO_SIM_DIR=/sys/devices/platform/$(cat "$sim/dev_name")/$(cat "$sim/bank0/chip_name")
  export DRIFTLESS_GPIO_SIM_DIR
  echo "gpio-sim: $DRIFTLESS_GPIO_SIM_DIR"
  if "$TESTS" --gtest_filter='KernelGpioSim.*'; then record gpio-sim PASS; else record gpio-sim "FAIL gtest"; fi
else
  record gpio-sim "FAIL could not configure gpio-sim through configfs"
fi

# --- hidapi on the MCP2221A emulator (uhid) ---------------------------------------------------
start_emulator() {
  rm -f "$scratch/emulator.ready"
  "$EMULATOR" --ready-file "$scratch/emulator.ready" --seed "$1" >"$scratch/emulator-$1.log" 2>&1 &
  emulator_pid=$!
  i=0
  while [ $i -lt 100 ]; do
    if [ -e "$scratch/emulator.ready" ] && ls /dev/hidraw* >/dev/null 2>&1; then return 0; fi
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}
stop_emulator() {
  kill -TERM "$emulator_pid" 2>/dev/null
  wait "$emulator_pid" 2>/dev/null
  cat "$scratch/emulator-$1.log"
}
if start_emulator 1; then
  echo "emulator up: $(ls /dev/hidraw*)"
  if "$TESTS" --gtest_filter='KernelMcp2221.*'; then record mcp2221-uhid PASS; else record mcp2221-uhid "FAIL gtest"; fi
  stop_emulator 1
else
  record mcp2221-uhid "FAIL the emulator's hidraw node did not appear"
  stop_emulator 1
fi

# --- the firmware through the emulated bridge ---------------------------------------------------
if [ -z "$FIRMWARE" ] || [ ! -x "$FIRMWARE" ]; then
  record firmware-session "FAIL no firmware binary ($FIRMWARE)"
elif start_emulator 2; then
  # A 5 s session must end on time: unit time counts from the loop's start on the board's own
  # clock, so the summary shows 5.0 s (one loop iteration more at most), never a negative or
  # runaway figure. A hang fails the step instead of stalling the guest until the host's timeout.
  timeout -s INT 60 "$FIRMWARE" --hal mcp2221 --uncalibrated --duration 5 --serial none >"$scratch/firmware.out" 2>&1
  rc=$?
  [ "$rc" -eq 124 ] && echo "firmware: still running after 60 s (sent SIGINT)"
  cat "$scratch/firmware.out"
  stop_emulator 2
  samples=$(sed -n 's/.*samples:[[:space:]]*\([0-9][0-9]*\).*/\1/p' "$scratch/firmware.out" | head -n 1)
  unit_s=$(sed -n 's/.*: \(-\{0,1\}[0-9][0-9.]*\) s of unit time in .*/\1/p' "$scratch/firmware.out" | head -n 1)
  if [ "$rc" -ne 0 ]; then
    record firmware-session "FAIL exit status $rc (unit time ${unit_s:-not printed} s)"
  elif [ -z "$unit_s" ] || ! awk -v t="$unit_s" 'BEGIN { exit !(t >= 5.0 && t < 5.5) }'; then
    record firmware-session "FAIL unit time ${unit_s:-not printed} s for --duration 5 (expected 5.0 to 5.5 s)"
  elif [ -z "$samples" ] || [ "$samples" -lt 1 ]; then
    # How many of the 1000 arrive depends on how fast qemu emulates the guest (395-433 on an idle
    # host, 83 with both cores busy): a throughput is a benchmark's figure, not a pass mark. What
    # must hold is that samples flow through the bridge and every loss is counted in the summary.
    record firmware-session "FAIL ${samples:-no} dual samples in 5 s: nothing came through the bridge"
  else
    echo "firmware: $samples samples in $unit_s s of unit time"
    record firmware-session PASS
  fi
else
  record firmware-session "FAIL the emulator's hidraw node did not appear"
  stop_emulator 2
fi
