#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "driftless/estimator/bias_filter.hpp"
#include "driftless/estimator/estimator.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

using test::SyntheticUnit;
using test::test_config;

// Runs the estimator on the synthetic unit for `seconds`; calls `each(step_index, output)` per sample.
template <typename Scalar, typename Each>
void run(SyntheticUnit& unit, Estimator<Scalar>& estimator, double seconds, Each each) {
  const double dt = 1.0 / unit.config.sample_rate_hz;
  const auto steps = static_cast<long>(seconds * unit.config.sample_rate_hz);
  for (long k = 0; k < steps; ++k) {
    each(k, estimator.step(est::cast_sample<Scalar>(unit.sample(static_cast<double>(k) * dt, dt))));
  }
}

template <typename Scalar>
void expect_within_3_sigma(const BiasFilter<Scalar>& f, const std::array<Eigen::Vector3d, 2>& truth, const char* what) {
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d err = f.bias(i).template cast<double>() - truth[static_cast<std::size_t>(i)];
    const Eigen::Vector3d sigma = f.sigma(i).template cast<double>();
    for (int a = 0; a < 3; ++a) {
      EXPECT_LT(std::abs(err(a)), 3.0 * sigma(a)) << what << " sensor " << i + 1 << " axis " << a << " err " << err(a)
                                                  << " sigma " << sigma(a);
    }
  }
}

TEST(EstimatorBiasFilter, ConstantBiasesConvergeWithin3Sigma) {
  SyntheticUnit unit;
  unit.config = test_config();
  unit.config.gyro.bias_random_walk = {1e-9, 1e-9};
  unit.config.accel.bias_random_walk = {1e-8, 1e-8};
  Estimator<double> estimator(unit.config);
  run(unit, estimator, 600.0, [](long, const EstimatorOutput&) {});
  expect_within_3_sigma(estimator.gyro_filter(), unit.gyro_bias, "gyro");
  expect_within_3_sigma(estimator.accel_filter(), unit.accel_bias, "accel");
  // And the filter has learned something: σ far below the turn-on prior.
  EXPECT_LT(estimator.gyro_filter().sigma(0).maxCoeff(), 1e-4);
  EXPECT_LT(estimator.accel_filter().sigma(1).maxCoeff(), 5e-3);
}

TEST(EstimatorBiasFilter, FloatBuildConvergesToo) {
  SyntheticUnit unit;
  unit.config = test_config();
  unit.config.gyro.bias_random_walk = {1e-9, 1e-9};
  unit.config.accel.bias_random_walk = {1e-8, 1e-8};
  Estimator<float> estimator(unit.config);
  run(unit, estimator, 600.0, [](long, const EstimatorOutputT<float>&) {});
  expect_within_3_sigma(estimator.gyro_filter(), unit.gyro_bias, "gyro");
  expect_within_3_sigma(estimator.accel_filter(), unit.accel_bias, "accel");
}

// For a random-walk bias of density K observed through noise of density N_diff for a fraction d
// of the time, switching fast against the filter time constant, the continuous Riccati equation
// gives σ∞² = K · N_diff / √d for every component (docs/estimator.md derives it).
double analytic_sigma(double k, double n1, double n2, double duty) {
  return std::sqrt(k * std::hypot(n1, n2) / std::sqrt(duty));
}

TEST(EstimatorBiasFilter, SigmaMatchesAnalyticSteadyStateWithin10Percent) {
  SyntheticUnit unit;
  unit.config = test_config();
  unit.config.schedule = {.dwell_s = 1.0, .transit_s = 0.2, .settle_s = 0.3, .amplitude_rad = std::acos(-1.0) / 2};
  unit.config.gyro.bias_random_walk = {1e-6, 1e-6};
  unit.config.accel.bias_random_walk = {1e-4, 1e-4};
  // The analytic figure is for biases alone: a landing estimate per move shares what the
  // accelerometers see across the servo axes (landing_angle_test.cpp).
  unit.config.geometry.landing_sigma_rad = 0.0;
  unit.gyro_bias_walk = 1e-6;
  unit.accel_bias_walk = 1e-4;
  Estimator<double> estimator(unit.config);
  Eigen::Matrix<double, 12, 1> sigma_sum = Eigen::Matrix<double, 12, 1>::Zero();
  long count = 0;
  const double rate = unit.config.sample_rate_hz;
  const double duty = (unit.config.schedule.dwell_s - unit.config.schedule.settle_s) / unit.config.schedule.dwell_s;
  run(unit, estimator, 2000.0, [&](long k, const EstimatorOutput&) {
    if (static_cast<double>(k) < 1000.0 * rate) return;
    sigma_sum.head<6>() += estimator.gyro_filter().covariance().diagonal().cwiseSqrt();
    sigma_sum.tail<6>() += estimator.accel_filter().covariance().diagonal().cwiseSqrt();
    ++count;
  });
  const double gyro_expected = analytic_sigma(1e-6, unit.config.gyro.noise_density[0], unit.config.gyro.noise_density[1], duty);
  const double accel_expected = analytic_sigma(1e-4, unit.config.accel.noise_density[0], unit.config.accel.noise_density[1], duty);
  const Eigen::Matrix<double, 12, 1> mean_sigma = sigma_sum / static_cast<double>(count);
  for (int j = 0; j < 12; ++j) {
    const double expected = j < 6 ? gyro_expected : accel_expected;
    EXPECT_NEAR(mean_sigma(j) / expected, 1.0, 0.10) << "state " << j << " σ " << mean_sigma(j) << " analytic " << expected;
  }
}

TEST(EstimatorBiasFilter, RandomWalkBiasIsTrackedWithHonestSigma) {
  SyntheticUnit unit;
  unit.config = test_config();
  unit.config.gyro.bias_random_walk = {4e-6, 4e-6};
  unit.gyro_bias_walk = 4e-6;
  Estimator<double> estimator(unit.config);
  const Eigen::Vector3d start = unit.gyro_bias[0];
  double nees_sum = 0.0;
  long count = 0;
  run(unit, estimator, 3000.0, [&](long k, const EstimatorOutput&) {
    if (k < 50 * 300 || k % 50 != 0) return;  // after convergence, once a second
    const auto& f = estimator.gyro_filter();
    Vec6 err;
    err << f.bias(0) - unit.gyro_bias[0], f.bias(1) - unit.gyro_bias[1];
    nees_sum += err.dot(f.covariance().ldlt().solve(err));
    ++count;
  });
  // The bias really moved, by many σ of the estimate...
  EXPECT_GT((unit.gyro_bias[0] - start).norm(), 10.0 * estimator.gyro_filter().sigma(0).maxCoeff());
  // ...and the estimate followed it: the mean NEES of a consistent 6-state filter is 6.
  const double mean_nees = nees_sum / static_cast<double>(count);
  EXPECT_GT(mean_nees, 3.0);
  EXPECT_LT(mean_nees, 10.0);
  expect_within_3_sigma(estimator.gyro_filter(), unit.gyro_bias, "gyro");
}

TEST(EstimatorBiasFilter, FiftySigmaOutlierIsGated) {
  SyntheticUnit unit;
  unit.config = test_config();
  Estimator<double> estimator(unit.config);
  run(unit, estimator, 300.0, [](long, const EstimatorOutput&) {});

  const double dt = 1.0 / unit.config.sample_rate_hz;
  long k = static_cast<long>(300.0 / dt) - 1;  // the last sample run() fed
  // Walk on to the next sample at which both sensors are settled (the tracker must see every command).
  while (true) {
    const DualImuSample next = unit.sample(static_cast<double>(k + 1) * dt, dt);
    // A margin of two samples keeps clear of the rounding edge at exactly settle_s.
    const ScheduleState now = schedule_at(unit.config.schedule, next.t_s);
    const ScheduleState earlier = schedule_at(unit.config.schedule, next.t_s - 2.0 * dt);
    if (earlier.settled[0] && earlier.settled[1] && earlier.phase_index == now.phase_index) break;
    estimator.step(next);
    ++k;
  }
  const auto rejected_before = estimator.gyro_filter().rejected_updates();
  const Vec6 state_before = estimator.gyro_filter().state();
  DualImuSample s = unit.sample(static_cast<double>(k + 1) * dt, dt);
  const double innovation_sigma = std::hypot(unit.config.gyro.noise_density[0], unit.config.gyro.noise_density[1]) / std::sqrt(dt);
  s.gyro_radps[0].x() += 50.0 * innovation_sigma;
  const EstimatorOutput& out = estimator.step(s);

  EXPECT_TRUE(out.flags & output_flags::filter_updated);
  EXPECT_TRUE(out.flags & output_flags::gyro_rejected);
  EXPECT_FALSE(out.flags & output_flags::accel_rejected);
  EXPECT_EQ(estimator.gyro_filter().rejected_updates(), rejected_before + 1);
  EXPECT_EQ(estimator.gyro_filter().state(), state_before);  // a random-walk predict leaves x alone
}

TEST(EstimatorBiasFilter, RunOfRejectionsWidensCovarianceAndReacquiresAStep) {
  SyntheticUnit unit;
  unit.config = test_config();
  Estimator<double> estimator(unit.config);
  run(unit, estimator, 300.0, [](long, const EstimatorOutput&) {});
  unit.gyro_bias[0].y() += 0.02;  // a shock: ~1.1 °/s, hundreds of σ
  const double dt = 1.0 / unit.config.sample_rate_hz;
  for (long k = 0; k < 50 * 200; ++k) estimator.step(unit.sample(300.0 + static_cast<double>(k) * dt, dt));
  EXPECT_GE(estimator.gyro_filter().recoveries(), 1u);
  expect_within_3_sigma(estimator.gyro_filter(), unit.gyro_bias, "gyro after step");
}

template <typename Scalar>
void expect_spd_over(long steps) {
  BiasFilterConfig config;
  config.bias_random_walk = {1e-6, 2e-6};
  BiasFilter<Scalar> filter(config, 0.005);
  const Geometry g;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  for (long k = 0; k < steps; ++k) {
    const int state = static_cast<int>((k / 1000) % 4);
    const auto r1 = sensor_to_body<Scalar>(g, 0, static_cast<Scalar>(kStateSigns[static_cast<std::size_t>(state)][0] * 1.5707963267948966));
    const auto r2 = sensor_to_body<Scalar>(g, 1, static_cast<Scalar>(kStateSigns[static_cast<std::size_t>(state)][1] * 1.5707963267948966));
    filter.predict(static_cast<Scalar>(0.005));
    const Vec3T<Scalar> y(static_cast<Scalar>(0.01 + 0.0017 * normal(rng)), static_cast<Scalar>(-0.02 + 0.0017 * normal(rng)),
                          static_cast<Scalar>(0.005 + 0.0017 * normal(rng)));
    filter.update(y, r1, r2);
    if (k % 10000 == 0 || k == steps - 1) {
      const auto& p = filter.covariance();
      ASSERT_EQ(p, p.transpose()) << "step " << k;
      const Eigen::SelfAdjointEigenSolver<Mat6T<Scalar>> eig(p);
      ASSERT_GT(eig.eigenvalues().minCoeff(), Scalar(0)) << "step " << k;
      ASSERT_TRUE(p.allFinite());
    }
  }
}

TEST(EstimatorBiasFilter, CovarianceStaysSymmetricPositiveDefiniteOverAMillionSteps) { expect_spd_over<double>(1'000'000); }
TEST(EstimatorBiasFilter, FloatCovarianceStaysSymmetricPositiveDefinite) { expect_spd_over<float>(200'000); }

// From the turn-on prior (0.35 rad/s per bias) through a long first dwell, where only the
// difference of the two sensors' biases is seen and P's eigenvalues soon span 1e-1 to 1e-9:
// single precision must follow double. With P held as a matrix it did not: its smallest
// eigenvalue went negative within seconds, every later sample was gated and the estimate ran off
// (the flight divergence of docs/mcu.md).
TEST(EstimatorBiasFilter, FloatFollowsDoubleFromTheTurnOnPriorThroughALongFirstDwell) {
  BiasFilterConfig config;  // the gyro's defaults: 12 states with the temperature coefficients
  constexpr double kDt = 0.005;
  BiasFilter<double> reference(config, kDt, {0.0, 0.0});
  BiasFilter<float> single(config, kDt, {0.0, 0.0});
  ASSERT_TRUE(single.has_temperature_coefficients());
  const Geometry g;
  const std::array<Eigen::Vector3d, 2> bias{Eigen::Vector3d(0.011, -0.023, 0.007), Eigen::Vector3d(-0.004, 0.017, 0.029)};
  const double noise = std::sqrt(2.0) * config.noise_density[0] / std::sqrt(kDt);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  for (long k = 0; k < 40'000; ++k) {
    // 20 s in the first state, then 5 s per state.
    const long dwell = k < 4000 ? 0 : 1 + (k - 4000) / 1000;
    const auto& signs = kStateSigns[static_cast<std::size_t>(dwell % 4)];
    const Eigen::Matrix3d r1 = sensor_to_body<double>(g, 0, signs[0] * 1.5707963267948966);
    const Eigen::Matrix3d r2 = sensor_to_body<double>(g, 1, signs[1] * 1.5707963267948966);
    const Eigen::Vector3d y = r1 * bias[0] - r2 * bias[1] + noise * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    reference.predict(kDt);
    single.predict(static_cast<float>(kDt));
    for (int i = 0; i < 2; ++i) {
      reference.observe_temperature(i, 25.0);
      single.observe_temperature(i, 25.0f);
    }
    reference.update(y, r1, r2);
    single.update(y.cast<float>(), r1.cast<float>(), r2.cast<float>());
    if (k % 500 != 0 && k != 39'999) continue;
    // A sample right at the gate may go either way in float; more than a few means divergence.
    ASSERT_LE(single.rejected_updates(), reference.rejected_updates() + 2) << "step " << k;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d sigma = reference.sigma(i);
      const Eigen::Vector3d sigma_float = single.sigma(i).cast<double>();
      const Eigen::Vector3d error = single.bias(i).cast<double>() - reference.bias(i);
      for (int a = 0; a < 3; ++a) {
        ASSERT_NEAR(sigma_float(a), sigma(a), 0.02 * sigma(a)) << "step " << k << " sensor " << i + 1 << " axis " << a;
        ASSERT_LT(std::abs(error(a)), 0.05 * sigma(a)) << "step " << k << " sensor " << i + 1 << " axis " << a;
      }
    }
  }
}

TEST(EstimatorBiasFilter, GaussMarkovDecaysStateAndBoundsVariance) {
  BiasFilterConfig config;
  config.bias_random_walk = {1e-3, 1e-3};
  config.bias_correlation_time_s = 10.0;
  config.initial_sigma = 1e-6;
  BiasFilter<double> filter(config, 0.01);
  for (int k = 0; k < 100000; ++k) filter.predict(0.01);
  // Stationary variance K²τ/2, instead of growing without bound.
  EXPECT_NEAR(filter.covariance()(0, 0), 1e-6 * 10.0 / 2.0, 1e-9);
}

}  // namespace
}  // namespace driftless::est
