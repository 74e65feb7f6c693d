#pragma once
// Gyro fit of one sensor: C_g (general), the g-sensitivity G and the bias as a knot chain, from
// rest windows (the Earth rate) and swing windows (the table rate about the vertical), together
// with the end-point rotations and the dwells' landings, whose prior is the accelerometer fit's
// result (mean and covariance). In a swing a landing error of φ turns the table rate into φ·rate
// of cross-axis rate, far above the gyro noise, so the swings sharpen the landings and, through
// them, the end points; C_g and G carry the rotations' uncertainty in their covariance.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "accel_fit.hpp"

namespace driftless::cal {

struct GyroFit {
  Eigen::Matrix3d scale_misalignment = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d g_sensitivity = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d scale_sigma = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d g_sensitivity_sigma = Eigen::Matrix3d::Zero();
  std::array<Eigen::Matrix3d, 2> end_rotation{};  // sensor_to_body at each end, updated by the gyro data
  Eigen::Matrix<double, 6, 6> end_covariance = Eigen::Matrix<double, 6, 6>::Zero();  // [δ−, δ+], body axes
  double rest_rms_radps = 0.0;
  double swing_rms_radps = 0.0;
  int rest_windows = 0;
  int swing_windows = 0;
  int rejected = 0;
  double variance_factor = 1.0;
};

// `windows`: this sensor's rest and swing windows.
GyroFit fit_gyro(const SensorFitSetup& setup, const AccelFit& accel, const std::vector<Window>& windows,
                 double noise_density, double bias_random_walk, double initial_sigma);

}  // namespace driftless::cal
