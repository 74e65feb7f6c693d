#pragma once
// Kalman filter for the biases of one quantity (gyro or accelerometer) of both sensors, its size
// fixed at compile time. The measurement is the difference of the de-rotated signals,
// y = z1 − z2 = R1 b1 − R2 b2 + n, so H = [R1, −R2].
//
// Without temperature coefficients the state is x = [b1; b2] in R⁶, each bias in its own sensor
// frame. With them each bias also has a coefficient, bias_i(t) = b_i + k_i·(T_i(t) − T_i,ref), so
// x = [k1; k2; b1; b2] in R¹² and H = [R1ΔT1, −R2ΔT2, R1, −R2]. The coefficients come first because
// their random walk goes in on every sample, and adding variance to state i of the factorised P
// costs O(i²) (ud_factor.hpp); the biases' far slower walk is gathered and goes in every
// kBiasWalkInterval_s. T_i,ref is sensor i's temperature at
// the first sample with a finite temperature after a reset; ΔT is what the temperature moved beyond
// BiasFilterConfig::temperature_deadband_c of it (0 within). bias(), sigma(), state() and
// covariance() always describe the current bias b + k·ΔT.
//
// With landing angles the state ends with δ = [δ1; δ2]: the angle by which each servo came to rest
// beyond where the de-rotation believed it, about its own axis u_i. A servo lands somewhere new on
// every move, so renew_landing() starts δ_i afresh (zero, the per-move variance, uncorrelated with
// everything else) whenever servo i is commanded. The caller de-rotates with the commanded angle
// plus landing_angle(i), so the difference carries only the remaining error:
// y = R1 b1 − R2 b2 − (δ1 − δ̂1)(u1 × f) + (δ2 − δ̂2)(u2 × f), f the body-frame signal; its columns
// in H are the `landing_columns` passed to update() (an extended Kalman filter whose nonlinearity,
// the rotation, is evaluated at the estimate).
#include <array>
#include <cstdint>

#include "driftless/estimator/bias_filter_config.hpp"
#include "driftless/estimator/types.hpp"
#include "driftless/estimator/ud_factor.hpp"

namespace driftless::est {

template <typename Scalar, bool TemperatureCoefficients, bool LandingAngles = false>
class FixedBiasFilter {
 public:
  // The state layout.
  static constexpr bool kTemperatureCoefficients = TemperatureCoefficients;
  static constexpr int kCoefficientOffset = 0;                       // k1 (3), k2 (3), with temperature coefficients only
  static constexpr int kBiasOffset = TemperatureCoefficients ? 6 : 0;  // b1 (3), b2 (3)
  static constexpr bool kLandingAngles = LandingAngles;
  static constexpr int kLandingOffset = TemperatureCoefficients ? 12 : 6;  // δ1, δ2, with landing angles only
  static constexpr int kStates = kLandingOffset + (LandingAngles ? 2 : 0);
  static constexpr int bias_offset(int sensor) { return kBiasOffset + 3 * sensor; }
  static constexpr int coefficient_offset(int sensor) { return kCoefficientOffset + 3 * sensor; }
  static constexpr int landing_offset(int sensor) { return kLandingOffset + sensor; }
  // The biases' random walk (and Gauss–Markov decay) is applied once this much time has gathered:
  // per sample it adds some 1e-4 of their settled variance (K·dt/N: K the walk, N the difference's
  // noise density), so gathering 50 ms of it leaves the filter short of at most 0.2 % of that
  // variance, while it saves an O(n²) update per bias per sample.
  static constexpr double kBiasWalkInterval_s = 0.05;

  using Vec3 = Vec3T<Scalar>;
  using Mat3 = Mat3T<Scalar>;
  using Vec6 = Vec6T<Scalar>;
  using Mat6 = Mat6T<Scalar>;
  using State = Eigen::Matrix<Scalar, kStates, 1>;
  using Jacobian = Eigen::Matrix<Scalar, 3, kStates>;
  using BiasMap = Eigen::Matrix<Scalar, 6, kStates>;
  using LandingColumns = Eigen::Matrix<Scalar, 3, kSensorCount>;

  // `measurement_variance`: per axis of y, from both sensors' noise densities and the sample
  // interval. `landing_variance`: of each servo's landing angle after a move (rad²; used only with
  // landing angles).
  FixedBiasFilter(const BiasFilterConfig& config, Scalar measurement_variance,
                  std::array<Scalar, kSensorCount> landing_variance = {Scalar(0), Scalar(0)});

  void reset();
  void predict(Scalar dt_s);
  // Sensor `sensor`'s die temperature for this sample, before update() and bias(). A NaN (no
  // reading) keeps the last finite ΔT. Does nothing without temperature coefficients.
  void observe_temperature(int sensor, Scalar temp_c);
  // `landing_columns`: ∂y/∂δ, column i for servo i (ignored without landing angles).
  BiasUpdateT<Scalar> update(const Vec3& difference, const Mat3& r1, const Mat3& r2,
                    const LandingColumns& landing_columns = LandingColumns::Zero());
  // Servo `sensor` was commanded to move: wherever it lands is new (does nothing without landing angles).
  void renew_landing(int sensor);
  // The biases have probably stepped (a shock): adds sigma² to their variances so the filter
  // re-acquires them, and counts a recovery. The temperature coefficients and landings are left
  // as they are: a shock steps the biases.
  void widen_biases(Scalar sigma);
  // The landing errors seen through another quantity: residual = columns·(δ − δ̂) + n, n with
  // covariance `noise`, the biases of this filter not in it (the gyro difference while the unit
  // turns, for the accelerometer filter's landings). Does nothing without landing angles.
  void observe_landing(const Vec3& residual, const LandingColumns& columns, const Mat3& noise);
  Scalar measurement_variance() const { return measurement_variance_; }
  // Per axis of y, from now on (the noise densities found in the data: NoiseTuner).
  void set_measurement_variance(Scalar variance) { measurement_variance_ = variance; }

  // The current biases [b1 + k1ΔT1; b2 + k2ΔT2] and their covariance.
  Vec6 state() const;
  Mat6 covariance() const;
  Vec3 bias(int sensor) const;
  Vec3 sigma(int sensor) const;
  // Temperature coefficient k_i and its σ (zero without the coefficient states).
  Vec3 temperature_coefficient(int sensor) const;
  Vec3 temperature_coefficient_sigma(int sensor) const;
  Scalar temperature_offset(int sensor) const { return delta_t_[static_cast<std::size_t>(sensor)]; }
  // δ̂_i and its σ, rad (zero without landing angles).
  Scalar landing_angle(int sensor) const;
  Scalar landing_sigma(int sensor) const;

  std::uint32_t accepted_updates() const { return accepted_; }
  std::uint32_t rejected_updates() const { return rejected_; }
  std::uint32_t recoveries() const { return recoveries_; }

 private:
  // Maps the 12-state to the current biases: [diag(ΔT1·I₃, ΔT2·I₃), I₆].
  BiasMap current_bias_map() const
    requires TemperatureCoefficients;
  // Adds the biases' wander over the time gathered since the last time.
  void propagate_biases();
  // The accepted measurement h·x + n, n of variance `variance` on each axis independently; `hu`
  // is h·U with the factors as they are on entry.
  void apply_axes(const Jacobian& h, const Jacobian& hu, const Vec3& innovation, Scalar variance);

  BiasFilterConfig config_;
  Scalar measurement_variance_;
  std::array<Scalar, kSensorCount> landing_variance_;
  State x_;
  // P as U·D·Uᵀ (ud_factor.hpp): in single precision P itself loses its positive definiteness.
  UdFactor<Scalar, kStates> p_;
  Scalar pending_bias_dt_s_ = 0;  // time whose bias wander is not in p_ yet
  std::array<bool, kSensorCount> have_reference_{};
  std::array<Scalar, kSensorCount> reference_c_{};
  std::array<Scalar, kSensorCount> delta_t_{};
  std::uint32_t accepted_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t recoveries_ = 0;
  int consecutive_rejections_ = 0;
};

extern template class FixedBiasFilter<double, false, false>;
extern template class FixedBiasFilter<double, true, false>;
extern template class FixedBiasFilter<double, false, true>;
extern template class FixedBiasFilter<double, true, true>;
extern template class FixedBiasFilter<float, false, false>;
extern template class FixedBiasFilter<float, true, false>;
extern template class FixedBiasFilter<float, false, true>;
extern template class FixedBiasFilter<float, true, true>;

}  // namespace driftless::est
