#pragma once
// The truth in the estimator's own coordinates: what each bias filter should hold, so that an
// estimate is compared with like. The filters' biases live after the calibration's correction
// (C⁻¹·b, with the g-sensitivity compensated), so a calibrated unit's raw bias is not what they
// estimate. The bench scores with this, and the firmware's truth.csv carries it for the report.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>

#include "driftless/estimator/calibration.hpp"
#include "driftless/estimator/estimator_config.hpp"
#include "driftless/sim_hal/calibration_truth.hpp"
#include "driftless/sim_hal/truth.hpp"

namespace driftless::simboard {

// The true rate and specific force at sensor k, in S_k, without the airframe vibration (which is
// zero-mean: a bias filter never holds it).
Eigen::Vector3d scored_rate(const sim::TruthSample& t, std::size_t k);
Eigen::Vector3d scored_force(const sim::TruthSample& t, std::size_t k);

// The simulator's true calibration of a unit in the symmetric gauge: end e of servo i as measured
// at de-rotation angle angle_rad[i][e] while the horn truly stands at true_angle_rad[i][e].
using EndAngles = std::array<std::array<double, 2>, 2>;
est::Calibration truth_calibration(const sim::UnitCalibrationTruth& truth, const EndAngles& angle_rad,
                                   const EndAngles& true_angle_rad);
// The same with the end points at the angles the servos really settle at.
est::Calibration true_calibration(const sim::UnitCalibrationTruth& truth);

struct FilterBias {
  std::array<Eigen::Vector3d, 2> gyro, accel;  // per sensor, rad/s and m/s², in each sensor's frame
};

// The corrected noise-free measurement minus the true input de-rotated by `config` at `angle_rad`.
FilterBias filter_bias(const est::EstimatorConfig& config, const sim::UnitCalibrationTruth& unit,
                       const std::array<double, 2>& angle_rad, const sim::TruthSample& truth);

class FilterBiasTruth {
 public:
  // `firmware`: the estimator configuration the unit runs, its calibration applied.
  FilterBiasTruth(const est::EstimatorConfig& firmware, const sim::UnitCalibrationTruth& unit);

  // The corrected noise-free measurement minus the de-rotated true input. Uncalibrated it is the
  // true bias plus what scale, misalignment and end-point errors add at that end point (de-rotated
  // at the commanded angles, as the filter does); with a perfect calibration it is K·b. With
  // landing estimates on (a calibrated unit) it is de-rotated at the true angles, since the filter
  // holds each landing error apart from its biases.
  FilterBias at(const sim::TruthSample& truth, const std::array<double, 2>& commanded_rad) const;
  // The same where only the truth is known (truth.csv): the commanded end is the one whose settled
  // angle is nearest; empty while either servo moves or is more than 1° from an end, when the
  // filters take no update either.
  std::optional<FilterBias> at(const sim::TruthSample& truth) const;

 private:
  sim::UnitCalibrationTruth unit_;
  est::EstimatorConfig firmware_;
  est::EstimatorConfig at_true_angles_;
  bool landing_estimates_;
};

}  // namespace driftless::simboard
