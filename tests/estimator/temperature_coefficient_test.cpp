// The optional temperature-coefficient states: bias_i(t) = b_i + k_i·(T_i(t) − T_i,ref).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "driftless/estimator/bias_filter.hpp"
#include "driftless/estimator/estimator.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

using test::SyntheticUnit;

constexpr double kRampSeconds = 900.0;

// A unit warming by 25 °C in kRampSeconds (sensor 2 a little slower), with gyro and accel biases
// that follow the temperature far faster than the bias random walk the filter assumes.
SyntheticUnit warming_unit(double gyro_k_sigma, double accel_k_sigma) {
  SyntheticUnit unit;
  unit.config = test::test_config();
  unit.config.gyro.temperature_coefficient_sigma = gyro_k_sigma;
  unit.config.accel.temperature_coefficient_sigma = accel_k_sigma;
  // The truth here is exactly linear: the coefficients do not move.
  unit.config.gyro.temperature_coefficient_walk = 0.0;
  unit.config.accel.temperature_coefficient_walk = 0.0;
  unit.temp_start_c = {20.0, 21.0};
  unit.temp_rate_cps = {25.0 / kRampSeconds, 20.0 / kRampSeconds};
  unit.gyro_temp_coeff = {Eigen::Vector3d(2.0e-3, -1.5e-3, 1.0e-3), Eigen::Vector3d(-1.0e-3, 2.5e-3, -0.5e-3)};
  unit.accel_temp_coeff = {Eigen::Vector3d(4.0e-3, -3.0e-3, 2.0e-3), Eigen::Vector3d(-2.0e-3, 1.0e-3, 3.0e-3)};
  return unit;
}

struct RampResult {
  std::array<Eigen::Vector3d, 2> gyro_error;  // bias(i) − true current bias, at the end
  std::array<Eigen::Vector3d, 2> gyro_sigma;
  double output_rate_error = 0.0;  // |combined gyro − true rate|, at the end
  double mean_nees = 0.0;          // gyro, current biases, over the second half
};

template <typename Scalar>
RampResult run_ramp(SyntheticUnit& unit, Estimator<Scalar>& estimator) {
  const double dt = 1.0 / unit.config.sample_rate_hz;
  const auto steps = static_cast<long>(kRampSeconds * unit.config.sample_rate_hz);
  RampResult r;
  double nees_sum = 0.0;
  long nees_count = 0;
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const auto& out = estimator.step(est::cast_sample<Scalar>(unit.sample(t, dt)));
    if (k == steps - 1) r.output_rate_error = (out.gyro_radps.template cast<double>() - unit.body_rate).norm();
    if (k > steps / 2 && k % 10 == 0) {
      const auto& f = estimator.gyro_filter();
      Vec6 err;
      err << f.bias(0).template cast<double>() - unit.gyro_bias_at(0, t), f.bias(1).template cast<double>() - unit.gyro_bias_at(1, t);
      nees_sum += err.dot(f.covariance().template cast<double>().ldlt().solve(err));
      ++nees_count;
    }
  }
  const double t_end = static_cast<double>(steps - 1) * dt;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& f = estimator.gyro_filter();
    r.gyro_error[i] = f.bias(static_cast<int>(i)).template cast<double>() - unit.gyro_bias_at(i, t_end);
    r.gyro_sigma[i] = f.sigma(static_cast<int>(i)).template cast<double>();
  }
  r.mean_nees = nees_sum / static_cast<double>(nees_count);
  return r;
}

TEST(EstimatorTemperatureCoefficient, ZeroSigmaIsTheSixStateFilter) {
  BiasFilterConfig c;
  c.temperature_coefficient_sigma = 0.0;
  BiasFilter<double> f(c, 0.02);
  EXPECT_FALSE(f.has_temperature_coefficients());
  f.observe_temperature(0, 30.0);
  f.observe_temperature(0, 40.0);
  EXPECT_EQ(f.temperature_offset(0), 0.0);
  EXPECT_EQ(f.temperature_coefficient(0), Eigen::Vector3d::Zero());
}

// Off, the temperatures are ignored bit for bit: the 6-state filter of a unit that warms up equals
// that of one that does not (same noise draws; the biases themselves do not move here).
TEST(EstimatorTemperatureCoefficient, OffIgnoresTemperatureBitForBit) {
  SyntheticUnit warming = warming_unit(0.0, 0.0);
  warming.gyro_temp_coeff = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  warming.accel_temp_coeff = warming.gyro_temp_coeff;
  SyntheticUnit constant = warming;
  constant.temp_rate_cps = {0.0, 0.0};
  Estimator<double> a(warming.config);
  Estimator<double> b(constant.config);
  const double dt = 1.0 / warming.config.sample_rate_hz;
  for (long k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * dt;
    const EstimatorOutput oa = a.step(warming.sample(t, dt));
    const EstimatorOutput& ob = b.step(constant.sample(t, dt));
    ASSERT_EQ(oa.gyro_radps, ob.gyro_radps) << k;
    ASSERT_EQ(oa.accel_mps2, ob.accel_mps2) << k;
  }
  EXPECT_EQ(a.gyro_filter().state(), b.gyro_filter().state());
  EXPECT_EQ(a.accel_filter().covariance(), b.accel_filter().covariance());
}

TEST(EstimatorTemperatureCoefficient, RampRecoversCoefficientsWithin3SigmaAndCorrectsOutput) {
  SyntheticUnit unit = warming_unit(5e-3, 2e-2);
  Estimator<double> estimator(unit.config);
  const RampResult r = run_ramp(unit, estimator);
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d gyro_k_err = estimator.gyro_filter().temperature_coefficient(i) - unit.gyro_temp_coeff[k];
    const Eigen::Vector3d accel_k_err = estimator.accel_filter().temperature_coefficient(i) - unit.accel_temp_coeff[k];
    const Eigen::Vector3d gyro_k_sigma = estimator.gyro_filter().temperature_coefficient_sigma(i);
    const Eigen::Vector3d accel_k_sigma = estimator.accel_filter().temperature_coefficient_sigma(i);
    for (int a = 0; a < 3; ++a) {
      EXPECT_LT(std::abs(gyro_k_err(a)), 3.0 * gyro_k_sigma(a)) << "gyro k sensor " << i + 1 << " axis " << a;
      EXPECT_LT(std::abs(accel_k_err(a)), 3.0 * accel_k_sigma(a)) << "accel k sensor " << i + 1 << " axis " << a;
      EXPECT_LT(std::abs(r.gyro_error[k](a)), 3.0 * r.gyro_sigma[k](a)) << "gyro bias sensor " << i + 1 << " axis " << a;
    }
    // The coefficients are learned to a small fraction of their size, not just to their prior.
    EXPECT_LT(gyro_k_sigma.maxCoeff(), 2e-5);
    // The coefficients see what the temperature moved beyond the deadband.
    EXPECT_NEAR(estimator.gyro_filter().temperature_offset(i),
                unit.temperature(k, kRampSeconds - 0.02) - unit.temp_start_c[k] - unit.config.gyro.temperature_deadband_c, 1e-12);
  }
  // The combined rate: noise-limited (per-sample noise 8.73e-5·√50/√2 ≈ 4.4e-4 rad/s per axis).
  EXPECT_LT(r.output_rate_error, 2.5e-3);
  EXPECT_GT(r.mean_nees, 6.0 / 3.0);
  EXPECT_LT(r.mean_nees, 6.0 * 2.0);
}

TEST(EstimatorTemperatureCoefficient, WithoutTheStatesTheBiasLagsTheRamp) {
  SyntheticUnit with_unit = warming_unit(5e-3, 2e-2);
  SyntheticUnit without_unit = warming_unit(0.0, 0.0);
  // The lag is a lasting innovation mean: the step detector sees it and, left to widen, would hide
  // the lag this test measures. It only flags here.
  for (SyntheticUnit* u : {&with_unit, &without_unit}) {
    u->config.step_detector.widen = false;
    u->config.step_detector.run_uncalibrated = true;  // the synthetic unit has no scale errors
  }
  Estimator<double> with(with_unit.config);
  Estimator<double> without(without_unit.config);
  const RampResult on = run_ramp(with_unit, with);
  const RampResult off = run_ramp(without_unit, without);
  // Lag ≈ bias rate (up to 5.6e-5 rad/s²) × the random-walk filter's time constant (tens of s).
  double worst_off = 0.0, worst_on = 0.0, worst_off_in_sigma = 0.0;
  for (std::size_t i = 0; i < 2; ++i) {
    worst_off = std::max(worst_off, off.gyro_error[i].cwiseAbs().maxCoeff());
    worst_on = std::max(worst_on, on.gyro_error[i].cwiseAbs().maxCoeff());
    worst_off_in_sigma = std::max(worst_off_in_sigma, off.gyro_error[i].cwiseQuotient(off.gyro_sigma[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(worst_off, 5e-4);
  EXPECT_GT(worst_off_in_sigma, 10.0);  // and its σ does not own up to it
  EXPECT_LT(worst_on, 0.1 * worst_off);
  EXPECT_GT(off.mean_nees, 10.0 * 6.0);
  EXPECT_GT(without.gyro_step_detector().detections(), 0u);
  EXPECT_EQ(with.gyro_step_detector().detections(), 0u);
}

TEST(EstimatorTemperatureCoefficient, FloatBuildTracksTheRampToo) {
  SyntheticUnit unit = warming_unit(5e-3, 2e-2);
  Estimator<float> estimator(unit.config);
  const RampResult r = run_ramp(unit, estimator);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(r.gyro_error[i].cwiseAbs().maxCoeff(), 2e-4) << i;
  EXPECT_LT(r.output_rate_error, 2.5e-3);
}

TEST(EstimatorTemperatureCoefficient, ReferenceIsTheFirstFiniteTemperatureAndNaNHoldsTheOffset) {
  BiasFilterConfig c;
  c.temperature_coefficient_sigma = 1e-3;
  c.temperature_deadband_c = 0.0;
  BiasFilter<double> f(c, 0.02);
  ASSERT_TRUE(f.has_temperature_coefficients());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  f.observe_temperature(0, nan);
  EXPECT_EQ(f.temperature_offset(0), 0.0);
  f.observe_temperature(0, 30.0);
  f.observe_temperature(1, 31.5);
  EXPECT_EQ(f.temperature_offset(0), 0.0);
  f.observe_temperature(0, 35.0);
  EXPECT_EQ(f.temperature_offset(0), 5.0);
  f.observe_temperature(0, nan);
  EXPECT_EQ(f.temperature_offset(0), 5.0);
  // An update with a NaN seen leaves everything finite.
  const BiasUpdate u = f.update(Eigen::Vector3d(0.01, 0.0, -0.01), Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity());
  EXPECT_TRUE(u.accepted);
  EXPECT_TRUE(f.state().allFinite());
  EXPECT_TRUE(f.covariance().allFinite());
  f.reset();
  f.observe_temperature(0, 40.0);
  EXPECT_EQ(f.temperature_offset(0), 0.0);  // a reset takes a new reference
}

TEST(EstimatorTemperatureCoefficient, TheCoefficientsSeeOnlyWhatMovesBeyondTheDeadband) {
  BiasFilterConfig c;
  c.temperature_coefficient_sigma = 1e-3;
  c.temperature_deadband_c = 0.25;
  BiasFilter<double> f(c, 0.02);
  f.observe_temperature(0, 30.0);
  for (const double t : {30.1, 29.8, 30.25, 29.75}) {
    f.observe_temperature(0, t);
    EXPECT_EQ(f.temperature_offset(0), 0.0) << t;
  }
  f.observe_temperature(0, 31.0);
  EXPECT_DOUBLE_EQ(f.temperature_offset(0), 0.75);
  f.observe_temperature(0, 28.0);
  EXPECT_DOUBLE_EQ(f.temperature_offset(0), -1.75);
}

// A die temperature that only flickers by its reading's steps (0.094 °C in the reference
// recording) within the deadband leaves the filter exactly as a steady one does: the
// coefficients are neither observed nor used.
TEST(EstimatorTemperatureCoefficient, AFlickeringTemperatureWithinTheDeadbandChangesNothing) {
  SyntheticUnit flicker = warming_unit(5e-3, 2e-2);
  flicker.temp_rate_cps = {0.0, 0.0};
  flicker.gyro_temp_coeff = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  flicker.accel_temp_coeff = flicker.gyro_temp_coeff;
  SyntheticUnit steady = flicker;
  Estimator<double> a(flicker.config);
  Estimator<double> b(steady.config);
  const double dt = 1.0 / flicker.config.sample_rate_hz;
  for (long k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * dt;
    est::DualImuSample s = flicker.sample(t, dt);
    const est::DualImuSample r = steady.sample(t, dt);
    for (std::size_t i = 0; i < 2; ++i) s.temp_c[i] += 0.094 * static_cast<double>((k / 37 + static_cast<long>(i)) % 3 - 1);
    const EstimatorOutput oa = a.step(s);
    const EstimatorOutput& ob = b.step(r);
    ASSERT_EQ(oa.gyro_radps, ob.gyro_radps) << k;
    ASSERT_EQ(oa.accel_mps2, ob.accel_mps2) << k;
  }
  EXPECT_EQ(a.gyro_filter().temperature_coefficient_sigma(0), b.gyro_filter().temperature_coefficient_sigma(0));
}

TEST(EstimatorTemperatureCoefficient, CurrentBiasCovarianceMatchesSigma) {
  SyntheticUnit unit = warming_unit(5e-3, 2e-2);
  Estimator<double> estimator(unit.config);
  run_ramp(unit, estimator);
  const auto& f = estimator.gyro_filter();
  const Vec6 diag_sigma = f.covariance().diagonal().cwiseSqrt();
  for (int i = 0; i < 2; ++i)
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(diag_sigma(3 * i + a), f.sigma(i)(a), 1e-12);
}

TEST(EstimatorTemperatureCoefficient, ConfigRejectsNegativeOrNonFiniteFields) {
  EstimatorConfig c;
  c.gyro.temperature_coefficient_sigma = -1.0;
  c.accel.temperature_coefficient_walk = std::numeric_limits<double>::quiet_NaN();
  const std::vector<ConfigError> errors = validate(c);
  const auto has = [&](const std::string& field) {
    return std::any_of(errors.begin(), errors.end(), [&](const ConfigError& e) { return e.field == field; });
  };
  EXPECT_TRUE(has("gyro.temperature_coefficient_sigma"));
  EXPECT_TRUE(has("accel.temperature_coefficient_walk"));
  EXPECT_FALSE(has("gyro.temperature_coefficient_walk"));
  EXPECT_EQ(errors.size(), 2u);
}

}  // namespace
}  // namespace driftless::est
