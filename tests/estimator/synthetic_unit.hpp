#pragma once
// A minimal stand-alone model of the rotating unit for estimator tests: m_i = R_iᵀ x + b_i + n_i
// with R_i built from Eigen::AngleAxis, independent of the estimator's own rotation code.
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "driftless/estimator/estimator.hpp"

namespace driftless::test {

struct SyntheticUnit {
  est::EstimatorConfig config;
  std::array<Eigen::Vector3d, 2> gyro_bias{Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(-0.015, 0.025, 0.005)};
  std::array<Eigen::Vector3d, 2> accel_bias{Eigen::Vector3d(0.3, -0.4, 0.5), Eigen::Vector3d(-0.2, 0.6, -0.1)};
  Eigen::Vector3d body_rate{1e-5, -3e-5, 4e-5};
  Eigen::Vector3d specific_force{0.1, -0.2, 9.80665};
  // A sinusoidal part of the motion (vibration, a wobbling airframe), added to both.
  Eigen::Vector3d rate_wobble = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_wobble = Eigen::Vector3d::Zero();
  double wobble_hz = 0.0;
  // Sensor 2 samples this long after sensor 1 (the sample carries it).
  double sensor2_offset_s = 0.0;
  // True rate random walk of the biases (per sensor, same for all axes), units/s/√Hz.
  double gyro_bias_walk = 0.0;
  double accel_bias_walk = 0.0;
  // Die temperature T_i(t) = temp_start_c + temp_rate_cps·t; the biases above hold at the start
  // temperature and move by the coefficients times T_i(t) − temp_start_c.
  std::array<double, 2> temp_start_c{25.0, 25.0};
  std::array<double, 2> temp_rate_cps{0.0, 0.0};
  std::array<Eigen::Vector3d, 2> gyro_temp_coeff{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> accel_temp_coeff{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // Each servo comes to rest this far (uniform ±) from its command, afresh on every move.
  double landing_spread_rad = 0.0;
  std::array<double, 2> landing_rad{};  // the current landing error of each servo
  std::mt19937_64 rng{12345};
  std::normal_distribution<double> normal{0.0, 1.0};

  Eigen::Matrix3d rotation(int sensor, double angle) const {
    const auto i = static_cast<std::size_t>(sensor);
    return Eigen::AngleAxisd(angle, config.geometry.axis[i]).toRotationMatrix() * config.geometry.mounting[i];
  }

  Eigen::Vector3d noise(double density, double dt) {
    const double sigma = density / std::sqrt(dt);
    return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * sigma;
  }

  // One step of a random walk of density k over dt: σ = k·√dt.
  Eigen::Vector3d walk_step(double k, double dt) {
    return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * (k * std::sqrt(dt));
  }

  double temperature(std::size_t sensor, double t) const { return temp_start_c[sensor] + temp_rate_cps[sensor] * t; }
  Eigen::Vector3d gyro_bias_at(std::size_t sensor, double t) const {
    return gyro_bias[sensor] + gyro_temp_coeff[sensor] * (temperature(sensor, t) - temp_start_c[sensor]);
  }
  Eigen::Vector3d accel_bias_at(std::size_t sensor, double t) const {
    return accel_bias[sensor] + accel_temp_coeff[sensor] * (temperature(sensor, t) - temp_start_c[sensor]);
  }

  // The sample at schedule time t, each servo at its commanded angle plus its landing error
  // (settled at once: the estimator does not use a servo in transit).
  est::DualImuSample sample(double t, double dt) {
    const est::ScheduleState state = est::schedule_at(config.schedule, t);
    est::DualImuSample s;
    s.t_s = t;
    s.sensor2_offset_s = sensor2_offset_s;
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      s.command_rad[k] = state.command_rad[k];
      if (landing_spread_rad > 0.0 && (!started_ || state.command_rad[k] != last_command_[k])) {
        landing_rad[k] = landing_spread_rad * (2.0 * uniform(rng) - 1.0);
        last_command_[k] = state.command_rad[k];
      }
      const Eigen::Matrix3d r = rotation(i, state.command_rad[k] + landing_rad[k]);
      if (gyro_bias_walk > 0.0) gyro_bias[k] += walk_step(gyro_bias_walk, dt);
      if (accel_bias_walk > 0.0) accel_bias[k] += walk_step(accel_bias_walk, dt);
      const double wobble = std::sin(2.0 * std::numbers::pi * wobble_hz * (t + (k == 1 ? sensor2_offset_s : 0.0)));
      s.gyro_radps[k] = r.transpose() * (body_rate + wobble * rate_wobble) + gyro_bias_at(k, t) + noise(config.gyro.noise_density[k], dt);
      s.accel_mps2[k] = r.transpose() * (specific_force + wobble * force_wobble) + accel_bias_at(k, t) +
                        noise(config.accel.noise_density[k], dt);
      s.temp_c[k] = temperature(k, t);
    }
    started_ = true;
    return s;
  }

 private:
  std::uniform_real_distribution<double> uniform{0.0, 1.0};
  bool started_ = false;
  std::array<double, 2> last_command_{};
};

// Datasheet-grade MPU6050 noise, fast schedule: the configuration most tests start from.
inline est::EstimatorConfig test_config(double rate_hz = 50.0) {
  est::EstimatorConfig c;
  c.sample_rate_hz = rate_hz;
  c.schedule = {.dwell_s = 2.0, .transit_s = 0.3, .settle_s = 0.5, .amplitude_rad = std::acos(-1.0) / 2};
  return c;
}

}  // namespace driftless::test
