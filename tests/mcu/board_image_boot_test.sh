#!/usr/bin/env bash
# The board image (driftless-m4f.elf) on QEMU's netduinoplus2, an STM32F405 whose RCC, I2C and DMA
# QEMU leaves unimplemented (reads 0, writes logged) and whose timers, EXTI, SYSCFG and USARTs it
# models. No sensor can answer there; what this proves is the image's start on the chip's memory
# map: it boots from 0x08000000 with its vector table, brings the clocks up as far as the missing
# crystal lets it (and falls back to the internal oscillator), sets the pins, the I2C peripheral
# and both DMA streams as the backends' host tests expect, keeps trying the sensors, and never
# faults or resets while it does (a reset would run the clock start again). And it says why it
# cannot start: QEMU's DMA moves no byte, so the first transmit run the image starts is read out
# of the chip's RAM (the monitor's pmemsave at the run's address and length, from the DMA stream's
# logged register writes) and driftless-recv must find the unit's STATUSTEXT in it.
#   board_image_boot_test.sh QEMU IMAGE WORK_DIR DRIFTLESS_RECV
set -euo pipefail
qemu=$1
image=$2
work=$3
recv=$4
mkdir -p "$work"
log=$work/unimplemented.log
first_run=$work/first_transmit_run.bin
rm -f "$log" "$first_run"
logged_value() {  # the value of the first logged write to DMA2 at OFFSET
  grep -F "DMA2: unimplemented device write (size 4, offset $1" "$log" | head -1 | sed 's/.*value \(0x[0-9a-f]*\))$/\1/'
}
status=0
{
  sleep 8
  address=$(logged_value 0x0c4)  # S7M0AR
  length=$(logged_value 0x0bc)   # S7NDTR
  if [[ -n "$address" && -n "$length" ]]; then echo "pmemsave $address $length \"$first_run\""; fi
  sleep 1
  echo quit
} | timeout 30 "$qemu" -M netduinoplus2 -nographic -monitor stdio -serial null -d unimp,guest_errors -D "$log" \
  -kernel "$image" >"$work/qemu.out" 2>&1 || status=$?
failures=0
check() {  # check DESCRIPTION EXPECTED ACTUAL
  if [[ "$2" == "$3" ]]; then echo "ok: $1 ($3)"; else echo "FAILED: $1: expected $2, got $3"; failures=$((failures + 1)); fi
}
count() { grep -c -F -- "$1" "$log" || true; }
check "QEMU ran the image for 8 s and quit when told to (status 0)" 0 "$status"
check "the image started once: the crystal enabled once (RCC CR, HSEON)" 1 "$(count 'RCC: unimplemented device write (size 4, offset 0x000, value 0x00010000)')"
check "without a crystal the HSE is switched off again and the core stays on HSI" 1 "$(count 'RCC: unimplemented device write (size 4, offset 0x000, value 0x00000000)')"
check "the system clock never switched to the PLL (RCC CFGR)" 0 "$(count 'RCC: unimplemented device write (size 4, offset 0x008')"
check "GPIOA, GPIOB, DMA2 clocks (RCC AHB1ENR)" 1 "$(count 'RCC: unimplemented device write (size 4, offset 0x030, value 0x00400003)')"
check "USART1 and SYSCFG clocks (RCC APB2ENR)" 1 "$(count 'RCC: unimplemented device write (size 4, offset 0x044, value 0x00004010)')"
check "PB7 (I2C1 SDA) alternate function 4" 1 "$(count 'GPIOB: unimplemented device write (size 4, offset 0x020, value 0x40000000)')"
check "PA10 (USART1 RX) alternate function 7" 1 "$(count 'GPIOA: unimplemented device write (size 4, offset 0x024, value 0x00000700)')"
check "I2C1 in fast mode from the 16 MHz APB1 (CCR, every set-up)" "value 0x0000800e)" \
  "$(grep -F 'I2C1: unimplemented device write (size 4, offset 0x01c' "$log" | sed 's/.*\(value [^ ]*\)$/\1/' | sort -u)"
check "the transmit stream on channel 4, memory to USART1 (DMA2 S7CR)" 1 "$(count 'DMA2: unimplemented device write (size 4, offset 0x0b8, value 0x08000454)')"
check "the receive stream running circular on channel 4 (DMA2 S2CR)" 1 "$(count 'DMA2: unimplemented device write (size 4, offset 0x040, value 0x08000511)')"
resets=$(count 'I2C1: unimplemented device write (size 4, offset 0x000, value 0x00008000)')
if [[ "$resets" -ge 3 ]]; then echo "ok: the sensors were tried again and again ($resets I2C resets after timeouts)"; else
  echo "FAILED: expected the loop's start to keep trying the sensors, saw $resets I2C resets"; failures=$((failures + 1)); fi
said=$("$recv" "$first_run" 2>&1 >/dev/null || true)
expected="driftless-recv: the unit says (critical): sensor 1 (MPU6050 at I2C address 0x68) did not start: "
if [[ "$said" == *"$expected"*"Check its wiring and power, that AD0 is low for this address, and imu.address1 in the configuration."* ]]; then
  echo "ok: the image's first transmit run says why it cannot start ($(wc -c <"$first_run") bytes)"
else
  echo "FAILED: the image's first transmit run should carry the STATUSTEXT \"$expected...\"; driftless-recv said:"
  echo "$said"
  failures=$((failures + 1))
fi
if [[ "$failures" -ne 0 ]]; then
  echo "---- QEMU's output ----"; cat "$work/qemu.out"
  exit 1
fi
