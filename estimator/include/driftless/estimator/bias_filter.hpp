#pragma once
// Kalman filter for the biases of one quantity (gyro or accelerometer) of both sensors:
// state x = [b1'; b2'] in R⁶, each in its own sensor frame. The measurement is the difference
// of the de-rotated signals, y = z1 − z2 = R1 b1' − R2 b2' + n, so H = [R1, −R2].
//
// Optionally (temperature_coefficient_sigma > 0) each bias also has a temperature coefficient:
// bias_i(t) = b_i + k_i·(T_i(t) − T_i,ref), x = [b1; b2; k1; k2] in R¹², H = [R1, −R2, R1ΔT1, −R2ΔT2].
// T_i,ref is sensor i's temperature at the first sample with a finite temperature after a reset.
// bias(), sigma(), state() and covariance() always describe the current bias b + k·ΔT.
#include <array>
#include <cstdint>

#include "driftless/estimator/types.hpp"

namespace driftless::est {

struct BiasFilterConfig {
  // White-noise density of each sensor's output, units/√Hz (rad/s/√Hz or m/s²/√Hz).
  std::array<double, kSensorCount> noise_density{8.73e-5, 8.73e-5};
  // Bias rate random walk of each sensor, units/s/√Hz (rad/s² /√Hz or m/s³/√Hz).
  std::array<double, kSensorCount> bias_random_walk{3.5e-6, 3.5e-6};
  // > 0: first-order Gauss–Markov bias with this correlation time and the steady-state
  // variance K²τ/2 implied by bias_random_walk; 0: pure random walk.
  double bias_correlation_time_s = 0.0;
  // Prior σ of each bias at turn-on (the datasheet's offset range).
  double initial_sigma = 0.35;
  // χ² threshold on the 3-dof normalised innovation; 16.27 rejects 0.1 % of good samples.
  double gate_chi2 = 16.27;
  // After this many consecutive rejected updates the bias has probably stepped (a shock):
  // widen P by recovery_sigma so the filter can re-acquire instead of gating forever.
  int max_consecutive_rejections = 200;
  double recovery_sigma = 0.05;
  // Prior σ of each temperature coefficient, units/°C; 0 leaves the coefficients out entirely
  // (the 6-state filter). Gyro default: the datasheet's ±0.154 °/s/°C.
  double temperature_coefficient_sigma = 2.7e-3;
  // Random walk of each temperature coefficient, units/°C/√s: the slope of a quadratic
  // dependence moves as the temperature does; may be 0. Gyro default: the datasheet quadratic
  // term's slope change over a 25 °C warm-up (≈2e-3 rad/s/°C) spread over an hour.
  double temperature_coefficient_walk = 3e-5;
};

struct BiasUpdate {
  bool accepted = false;
  bool recovered = false;  // this rejection triggered the covariance widening
  double nis = 0.0;        // normalised innovation squared νᵀ S⁻¹ ν
};

template <typename Scalar>
class BiasFilter {
 public:
  using Vec3 = Vec3T<Scalar>;
  using Mat3 = Mat3T<Scalar>;
  using Vec6 = Vec6T<Scalar>;
  using Mat6 = Mat6T<Scalar>;
  using Vec12 = Eigen::Matrix<Scalar, 12, 1>;
  using Mat12 = Eigen::Matrix<Scalar, 12, 12>;

  // `sample_interval_s` sets the per-sample measurement variance from the noise densities.
  BiasFilter(const BiasFilterConfig& config, double sample_interval_s);

  void reset();
  void predict(Scalar dt_s);
  // Sensor `sensor`'s die temperature for this sample, before update() and bias(). A NaN (no
  // reading) keeps the last finite ΔT. Does nothing without temperature coefficients.
  void observe_temperature(int sensor, Scalar temp_c);
  BiasUpdate update(const Vec3& difference, const Mat3& r1, const Mat3& r2);

  bool has_temperature_coefficients() const { return thermal_; }
  // The current biases [b1 + k1ΔT1; b2 + k2ΔT2] and their covariance.
  Vec6 state() const;
  Mat6 covariance() const;
  Vec3 bias(int sensor) const;
  Vec3 sigma(int sensor) const;
  // Temperature coefficient k_i and its σ (zero without the coefficient states).
  Vec3 temperature_coefficient(int sensor) const;
  Vec3 temperature_coefficient_sigma(int sensor) const;
  Scalar temperature_offset(int sensor) const { return delta_t_[static_cast<std::size_t>(sensor)]; }

  std::uint32_t accepted_updates() const { return accepted_; }
  std::uint32_t rejected_updates() const { return rejected_; }
  std::uint32_t recoveries() const { return recoveries_; }

 private:
  template <int N>
  void predict_states(Eigen::Matrix<Scalar, N, 1>& x, Eigen::Matrix<Scalar, N, N>& p, Scalar dt_s) const;
  template <int N>
  BiasUpdate update_states(Eigen::Matrix<Scalar, N, 1>& x, Eigen::Matrix<Scalar, N, N>& p,
                           const Eigen::Matrix<Scalar, 3, N>& h, const Vec3& difference);
  // Maps the 12-state to the current biases: [I₆, diag(ΔT1·I₃, ΔT2·I₃)].
  Eigen::Matrix<Scalar, 6, 12> current_bias_map() const;

  BiasFilterConfig config_;
  bool thermal_;
  Scalar measurement_variance_;  // per axis of y
  Vec6 x_;   // the 6-state filter (no temperature coefficients)
  Mat6 p_;
  Vec12 xt_;  // the 12-state filter (with them)
  Mat12 pt_;
  std::array<bool, kSensorCount> have_reference_{};
  std::array<Scalar, kSensorCount> reference_c_{};
  std::array<Scalar, kSensorCount> delta_t_{};
  std::uint32_t accepted_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t recoveries_ = 0;
  int consecutive_rejections_ = 0;
};

extern template class BiasFilter<double>;
extern template class BiasFilter<float>;

}  // namespace driftless::est
