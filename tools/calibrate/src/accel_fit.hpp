#pragma once
// Accelerometer fit of one sensor: C_a in the symmetric gauge, the actual sensor-to-body rotation
// at each servo end, each dwell's landing about the servo axis and the bias as a knot chain, by
// Gauss–Newton on the rest windows (f_B = g·up of the orientation). The landings are random
// effects: zero-mean with a spread estimated from the data (EM on their variance), so the end
// rotations are the mean over moves and their sigmas include how few moves there were.
#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "driftless/calibrate/procedure_data.hpp"

namespace driftless::cal {

struct SensorFitSetup {
  int sensor = 0;
  Eigen::Vector3d servo_axis = Eigen::Vector3d::UnitZ();
  std::array<double, 2> end_angle_rad{};
  std::array<Eigen::Matrix3d, 2> nominal_end{};  // nominal sensor_to_body at the end angles
  int runs = 1;
  double window_s = 1.0;
  double knot_spacing_s = 30.0;
  double gravity_mps2 = 9.81;
  double latitude_rad = 0.0;
  double landing_sigma_rad = 0.0;  // where the estimate of the landings' spread starts
};

// The rotation a window's command gives, relative to the end it belongs to (identity unless the
// pulse resolution changed during the recording).
Eigen::Matrix3d offset_from_end(const SensorFitSetup& setup, const Window& w);

struct AccelFit {
  Eigen::Matrix3d scale_misalignment = Eigen::Matrix3d::Identity();
  std::array<Eigen::Matrix3d, 2> end_rotation{};  // sensor_to_body at each end
  Eigen::Matrix<double, 6, 6> end_covariance = Eigen::Matrix<double, 6, 6>::Zero();  // [δ−, δ+], body axes
  std::vector<std::pair<int, int>> landing_dwells;  // (run, dwell) of each landing
  Eigen::VectorXd landing_rad;
  Eigen::MatrixXd rotation_covariance;  // of [δ−, δ+, landings]: what the gyro fit starts from
  double landing_sigma_rad = 0.0;       // the landings' estimated spread
  Eigen::Matrix3d scale_sigma = Eigen::Matrix3d::Zero();
  double rest_rms_mps2 = 0.0;
  int windows = 0;
  int rejected = 0;
  double variance_factor = 1.0;
};

AccelFit fit_accelerometer(const SensorFitSetup& setup, const std::vector<Window>& rest, double noise_density,
                           double bias_random_walk, double initial_sigma);

}  // namespace driftless::cal
