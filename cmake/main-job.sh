#!/usr/bin/env bash
# The main job: the firmware on the simulated unit. First the unit is calibrated as a person with
# a rotary table would do it (docs/calibration.md): the calibration-rig scenario is recorded and
# driftless-calibrate fits it. Then the same unit (same unit seed, other noise) runs the lab
# scenario with that calibration, recorded as a laptop would receive it, and the recording is
# turned into the paper's figures and a summary a person can read.
#   bash cmake/main-job.sh BUILD_DIR [SECONDS]
set -euo pipefail
build=${1:-build}
seconds=${2:-1800}
out=out/main-job
rm -rf "$out"
mkdir -p "$out"
echo "main job: calibrating simulated unit 1 on the virtual rotary table (six orientations, ~37 min of unit time)"
"$build/bin/driftless" --scenario calibration-rig --uncalibrated --unit-seed 1 --seed 1001 --quiet \
  --record "$out/calibration-rig.tlog" | tee "$out/calibration-rig-summary.txt"
"$build/bin/driftless-calibrate" "$out/calibration-rig.tlog" --latitude-deg 52 --out "$out/calibration.toml" \
  | tee "$out/calibration-fit.txt"
echo
echo "main job: the driftless firmware on the same simulated unit, lab scenario, ${seconds} s of unit time, calibrated"
"$build/bin/driftless" --scenario lab --unit-seed 1 --seed 1 --calibration "$out/calibration.toml" --duration "$seconds" --quiet \
  --record "$out/stream.tlog" --truth "$out/truth.csv" | tee "$out/firmware-summary.txt"
echo
echo "main job: receiving the recorded stream as the laptop would"
"$build/bin/driftless-recv" "$out/stream.tlog" --out "$out/run"
echo
echo "main job: figures and summary"
"$build/bin/driftless-report" "$out/run" --truth "$out/truth.csv" --calibration "$out/calibration.toml" --out "$out/report"
echo
echo "main job: calibration in $out/calibration.toml, figures in $out/report/*.png, summary in $out/report/summary.md"
