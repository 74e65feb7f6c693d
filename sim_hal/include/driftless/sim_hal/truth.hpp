#pragma once
// What really happened in the simulated world at one instant: the reference every estimate
// is scored against.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace driftless::sim {

struct TruthSample {
  double t_s = 0.0;
  // Inertial angular rate of the housing B and specific force f = a − g at B's origin, in B.
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_b_mps2 = Eigen::Vector3d::Zero();
  // The airframe vibration's part of the two above: sums of sinusoids, zero-mean with a bounded
  // integral, so it leaves no trace in the mean over a window of the continuous input. Samples of
  // it at the sample instants do leave one: a component near a multiple of the sample rate aliases
  // to near 0 Hz. Residuals of window means are therefore scored against the input without it.
  Eigen::Vector3d vibration_rate_b_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d vibration_force_b_mps2 = Eigen::Vector3d::Zero();
  // Servo angles θ_i, their rates and angular accelerations (output shaft, true, not commanded).
  double theta_rad[2] = {0.0, 0.0};
  double theta_rate_radps[2] = {0.0, 0.0};
  double theta_accel_radps2[2] = {0.0, 0.0};
  // Where each servo's drive is heading less this move's repeatability error: the angle it lands
  // at on average for its current command (the pulse it really gets, its end's offset, a fault's
  // stop short), about which each move scatters.
  double theta_mean_landing_rad[2] = {0.0, 0.0};
  // Every additive error except white noise and quantization, in S_i: turn-on + in-run +
  // temperature terms + bias steps (+ g-sensitivity·f_S for the gyro). Scale factor and
  // misalignment are not bias: m = C·x_S + bias + noise.
  Eigen::Vector3d gyro_bias_radps[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d accel_bias_mps2[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double temp_c[2] = {0.0, 0.0};  // die temperatures
  // The true inputs at sensor i, in S_i (servo rate, lever arm and vibration coupling
  // included): what a perfect sensor would put out.
  Eigen::Vector3d omega_s_radps[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d specific_force_s_mps2[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // The airframe vibration's part of the two above (directly and through the lever arm), in S_i.
  Eigen::Vector3d vibration_rate_s_radps[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d vibration_force_s_mps2[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // Attitude (maps B to N = ENU), velocity and position of B's origin in N.
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_n_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_n_m = Eigen::Vector3d::Zero();
  double ambient_temp_c = 0.0;
};

// One output sample of one chip, at the instant the chip took it: the true input at that sensor
// through the chip's own DLPF, unquantized (Mpu6050Model::ideal_output). The chip's reading
// there is C times this plus the chip's errors, nothing else.
struct ChipSampleTruth {
  int sensor = 0;  // 0 or 1
  double t_s = 0.0;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
};

}  // namespace driftless::sim
