#pragma once
// Test-side stand-in for a unit on a rotary table running the calibration procedure: the model
// of calibration.hpp with known parameters, random-walk biases and white noise, sampled through
// the procedure's timeline with the firmware's servo schedule. Independent of the fit's code.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "driftless/calibrate/recording.hpp"
#include "driftless/estimator/estimator_config.hpp"

namespace driftless::cal::test {

struct TrueSensor {
  Eigen::Matrix3d accel_scale = Eigen::Matrix3d::Identity();  // general, not in any gauge
  Eigen::Matrix3d gyro_scale = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d g_sensitivity = Eigen::Matrix3d::Zero();
  std::array<Eigen::Matrix3d, 2> end_rotation{};  // true sensor_to_body at −/+ end
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();   // at turn-on
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
};

// The truth expressed in the fit's gauge (C_a symmetric).
struct GaugeTruth {
  Eigen::Matrix3d accel_scale;
  Eigen::Matrix3d gyro_scale;
  Eigen::Matrix3d g_sensitivity;
  std::array<Eigen::Matrix3d, 2> end_rotation;
};
GaugeTruth in_symmetric_gauge(const TrueSensor& truth);

struct Step {
  int orientation = 0;
  double rest_s = 50.0;
  double swing_rate_dps = 30.0;  // 0: no swings
};

struct SimulatorOptions {
  std::uint64_t seed = 1;
  double latitude_deg = 52.0;
  std::vector<Step> steps{{0}, {1}, {2}, {3}, {4}, {5}};
  double reorient_s = 10.0;
  double turnaround_s = 0.5;  // the rate ramps over this long at each end of a swing leg
  double start_s = 0.0;       // the recording's first stamp
  // Each servo move lands off its end's mean rotation by a uniform(±this) angle about the servo
  // axis, as a hobby servo does (the truth's end rotations are the means).
  double servo_repeatability_deg = 0.2;
};

struct SimulatedProcedure {
  Recording recording;
  std::array<TrueSensor, 2> truth;
};

// Draws the sensors' parameters from the seed (MPU6050-like spreads) and simulates the steps.
SimulatedProcedure simulate_procedure(const SimulatorOptions& options, const est::EstimatorConfig& config);
// The same with the given sensors (another recording of the same unit).
SimulatedProcedure simulate_procedure(const SimulatorOptions& options, const est::EstimatorConfig& config,
                                      const std::array<TrueSensor, 2>& sensors);

}  // namespace driftless::cal::test
