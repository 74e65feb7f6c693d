#pragma once
// What a bias filter is told (noise model, prior, gating, temperature coefficients) and what one
// update reports.
#include <array>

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
  // The coefficients take part only as far as the temperature moves beyond this from its
  // reference, °C: ΔT = T − T_ref less its clamp to ±deadband. Within it the bias b alone
  // follows, as the random walk can, and the coefficients add no freedom that a temperature
  // steady but for its reading's steps would turn into noise (docs/estimator.md, "Temperature coefficients").
  double temperature_deadband_c = 0.25;
};

// In the filter's scalar: the step detector that reads it runs in that scalar too.
template <typename Scalar>
struct BiasUpdateT {
  bool accepted = false;
  bool recovered = false;  // this rejection triggered the covariance widening
  Scalar nis = 0;          // normalised innovation squared νᵀ S⁻¹ ν
  // L⁻¹ν with S = LLᵀ: unit white noise while the model holds (NaN if S was not positive definite).
  Vec3T<Scalar> whitened = Vec3T<Scalar>::Zero();
  Vec3T<Scalar> innovation = Vec3T<Scalar>::Zero();  // ν itself, in the measurement's units
};
using BiasUpdate = BiasUpdateT<double>;

}  // namespace driftless::est
