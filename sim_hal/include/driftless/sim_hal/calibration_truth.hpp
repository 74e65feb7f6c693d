#pragma once
// The simulated unit's true calibration parameters, what a calibration fit must recover and
// what tests and benchmarks score it against. Per sensor i (with servo i turning it):
//   accelerometer  m_a = C_a·f_S + b_a + n,   gyro  m_g = C_g·ω_S + b_g + G·f_S + n,
//   f_S, ω_S the true inputs in S_i = R_i(θ)ᵀ·(input in B),  R_i(θ) = Rot(u_i, θ)·M_i,
// and the servo settles at θ_end = commanded + end-point offset of that end (each move adds
// its own repeatability error on top, which is noise to a calibration, not a parameter).
// Biases are not listed: the running filter owns them.
#include <Eigen/Core>
#include <array>

namespace driftless::sim {

class World;

struct SensorCalibrationTruth {
  Eigen::Matrix3d accel_scale_misalignment = Eigen::Matrix3d::Identity();  // C_a
  Eigen::Matrix3d gyro_scale_misalignment = Eigen::Matrix3d::Identity();   // C_g
  Eigen::Matrix3d g_sensitivity = Eigen::Matrix3d::Zero();                 // G, (rad/s) per (m/s²)
  Eigen::Matrix3d mounting = Eigen::Matrix3d::Identity();                  // M_i
  Eigen::Vector3d servo_axis_b = Eigen::Vector3d::UnitZ();                 // u_i, unit length
  // Index 0: the end at the minimum pulse (commanded −90°), 1: at the maximum pulse (+90°).
  std::array<double, 2> commanded_angle_rad = {0.0, 0.0};
  std::array<double, 2> settled_angle_rad = {0.0, 0.0};  // commanded + end-point offset
  std::array<Eigen::Matrix3d, 2> sensor_to_body_at_end = {Eigen::Matrix3d::Identity(),
                                                          Eigen::Matrix3d::Identity()};  // Rot(u_i, θ_end)·M_i
};

struct UnitCalibrationTruth {
  std::array<SensorCalibrationTruth, 2> sensor;
};

// With sensor errors switched off (EffectSwitches::sensor_errors = false) C_a, C_g are the
// identity and G is zero, as the samples then are.
UnitCalibrationTruth calibration_truth(const World& world);
// Where servo i (0 or 1) comes to rest for a commanded angle, repeatability excluded.
double true_settled_angle_rad(const World& world, int servo, double commanded_angle_rad);

}  // namespace driftless::sim
