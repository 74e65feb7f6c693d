#pragma once
// The calibration a benchmark run loads: the unit (same unit seed) put through the calibration
// rig in a run of its own (other noise), recorded in memory as the firmware streams it, and fitted
// by driftless-calibrate's own fit. Also how far that fit is from the simulator's truth.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "driftless/calibrate/calibration_fit.hpp"
#include "driftless/estimator/calibration.hpp"
#include "driftless/sim_board/filter_bias_truth.hpp"
#include "driftless/sim_hal/calibration_truth.hpp"
#include "driftless/sim_hal/sensor_presets.hpp"

namespace driftless::bench {

// Fit error over truth, |fit − truth| / σ_fit, per parameter group and sensor (RMS and worst).
struct FitCheck {
  std::array<std::array<double, 2>, 4> rms_sigma{};    // [accel C, gyro C, G, end points][sensor]
  std::array<std::array<double, 2>, 4> worst_sigma{};
  std::array<std::array<double, 2>, 4> rms_error{};    // the same in SI (unitless, s, rad)
};
inline constexpr std::array<const char*, 4> kFitGroups{"accel scale/misalignment", "gyro scale/misalignment",
                                                      "gyro g-sensitivity", "end-point rotations"};

struct UnitCalibration {
  est::Calibration calibration;
  cal::CalibrationFit fit;
  FitCheck check;
  double wall_s = 0.0;
  std::string error;  // non-empty: the rig run or the fit failed (says which step)
};

// Markdown: per parameter group, the fit's error against the truth over all units, in σ of the fit
// and in edge units.
std::string fit_check_markdown(const std::vector<UnitCalibration>& units, std::uint64_t rig_seed_offset);

// The variant (world_variants.hpp) is applied to the rig too: an experiment with a term switched
// off calibrates that unit, not the full one.
UnitCalibration calibrate_unit(sim::UnitPreset preset, const std::string& variant, std::uint64_t unit_seed,
                               std::uint64_t rig_run_seed);

// The simulator's true calibration in the symmetric gauge (shared with the truth.csv writer).
using simboard::EndAngles;
using simboard::truth_calibration;

}  // namespace driftless::bench
