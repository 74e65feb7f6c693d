// The bias-step detector alone (white and stepped whitened innovations) and inside the estimator
// (a shock below the χ² gate, which only the innovations' lasting mean reveals).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "driftless/estimator/estimator.hpp"
#include "driftless/estimator/step_detector.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

constexpr double kDt = 0.005;  // 200 Hz, the firmware's rate

Vec3T<double> unit_normal(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return {normal(rng), normal(rng), normal(rng)};
}

TEST(EstimatorStepDetector, WhiteInnovationsNeverAlarm) {
  StepDetector<double> detector{StepDetectorConfig{}};
  std::mt19937_64 rng(3);
  double largest = 0.0;
  for (long k = 0; k < 2'000'000; ++k) {  // 10 000 s at 200 Hz
    const Vec3T<double> w = unit_normal(rng);
    EXPECT_FALSE(detector.update(w, 3.0 * w, kDt)) << "sample " << k;
    largest = std::max(largest, detector.statistic());
  }
  EXPECT_EQ(detector.detections(), 0u);
  EXPECT_LT(largest, StepDetectorConfig{}.threshold);
}

TEST(EstimatorStepDetector, ALastingMeanAlarmsOnceAndMeasuresTheStep) {
  StepDetector<double> detector{StepDetectorConfig{}};
  std::mt19937_64 rng(4);
  for (long k = 0; k < 20'000; ++k) detector.update(unit_normal(rng), unit_normal(rng), kDt);
  ASSERT_EQ(detector.detections(), 0u);
  // A mean of half a σ per axis; the innovations in their own units are 3 × the whitened ones.
  const Vec3T<double> step(0.5, -0.5, 0.5);
  double first_alarm_s = -1.0;
  for (long k = 0; k < 4'000; ++k) {
    const Vec3T<double> w = unit_normal(rng) + step;
    if (detector.update(w, 3.0 * w, kDt) && first_alarm_s < 0.0) first_alarm_s = static_cast<double>(k) * kDt;
  }
  EXPECT_GT(first_alarm_s, 0.0);
  EXPECT_LT(first_alarm_s, 2.0);  // the time constant
  EXPECT_EQ(detector.detections(), 1u);
  EXPECT_NEAR(detector.innovation_mean().norm(), 3.0 * step.norm(), 0.3 * 3.0 * step.norm());
  for (long k = 0; k < 4'000; ++k) detector.update(unit_normal(rng), unit_normal(rng), kDt);
  EXPECT_FALSE(detector.on());  // the step is gone: the mean decays and the alarm ends
}

TEST(EstimatorStepDetector, OutliersAndNonFiniteInnovationsCannotAlarm) {
  StepDetector<double> detector{StepDetectorConfig{}};
  std::mt19937_64 rng(5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (long k = 0; k < 20'000; ++k) {
    const Vec3T<double> w = k % 400 == 0 ? Vec3T<double>(1e6, -1e6, 1e6) : unit_normal(rng);
    EXPECT_FALSE(detector.update(w, w, kDt)) << "sample " << k;
    EXPECT_FALSE(detector.update(Vec3T<double>(nan, 0.0, 0.0), Vec3T<double>::Zero(), kDt));
  }
  EXPECT_EQ(detector.detections(), 0u);
  EXPECT_TRUE(detector.innovation_mean().allFinite());
}

TEST(EstimatorStepDetector, ResetForgetsTheMean) {
  StepDetector<double> detector{StepDetectorConfig{}};
  for (long k = 0; k < 1'000; ++k) detector.update(Vec3T<double>(2.0, 0.0, 0.0), Vec3T<double>(2.0, 0.0, 0.0), kDt);
  ASSERT_TRUE(detector.on());
  detector.reset();
  EXPECT_FALSE(detector.on());
  EXPECT_EQ(detector.statistic(), 0.0);
  EXPECT_EQ(detector.innovation_mean().norm(), 0.0);
}

struct ShockRun {
  std::uint32_t flagged_before = 0;  // samples flagged bias_step before the shock
  double first_alarm_after_s = -1.0;
  double error_10s_after = 0.0;  // sensor 1's gyro bias error 10 s after the shock, rad/s
  bool within_3_sigma_60s_after = false;
};

// Sensor 1's gyro bias steps by ~0.06 °/s at 300 s, about 2 σ of one sample's difference: the χ²
// gate lets every sample through, so without the detector the filter follows the step only at its
// own pace.
ShockRun run_shock(bool widen, bool run_uncalibrated = true) {
  test::SyntheticUnit unit;
  unit.config = test::test_config();
  unit.config.step_detector.widen = widen;
  unit.config.step_detector.run_uncalibrated = run_uncalibrated;  // the synthetic unit has no scale errors
  Estimator<double> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  ShockRun run;
  const auto steps = [&](double from_s, double to_s, auto&& each) {
    for (long k = std::lround(from_s / dt); k < std::lround(to_s / dt); ++k) {
      const double t = static_cast<double>(k) * dt;
      each(t, estimator.step(unit.sample(t, dt)));
    }
  };
  steps(0.0, 300.0, [&](double, const EstimatorOutput& out) { run.flagged_before += (out.flags & output_flags::bias_step) ? 1 : 0; });
  unit.gyro_bias[0] += Eigen::Vector3d(1.0e-3, -6e-4, 8e-4);
  steps(300.0, 310.0, [&](double t, const EstimatorOutput& out) {
    if ((out.flags & output_flags::bias_step) && run.first_alarm_after_s < 0.0) run.first_alarm_after_s = t - 300.0;
  });
  run.error_10s_after = (estimator.gyro_filter().bias(0) - unit.gyro_bias[0]).norm();
  steps(310.0, 360.0, [](double, const EstimatorOutput&) {});
  const Eigen::Vector3d error = estimator.gyro_filter().bias(0) - unit.gyro_bias[0];
  run.within_3_sigma_60s_after = (error.array().abs() <= 3.0 * estimator.gyro_filter().sigma(0).array()).all();
  return run;
}

TEST(EstimatorStepDetector, AShockBelowTheGateIsFlaggedAndReacquired) {
  const ShockRun widened = run_shock(true);
  const ShockRun flag_only = run_shock(false);
  EXPECT_EQ(widened.flagged_before, 0u);
  EXPECT_GT(widened.first_alarm_after_s, 0.0);
  EXPECT_LT(widened.first_alarm_after_s, 5.0);
  EXPECT_GT(flag_only.first_alarm_after_s, 0.0);
  EXPECT_TRUE(widened.within_3_sigma_60s_after);
  EXPECT_LT(widened.error_10s_after, 0.5 * flag_only.error_10s_after)
      << "widened " << widened.error_10s_after << " rad/s, flag only " << flag_only.error_10s_after << " rad/s";
}

TEST(EstimatorStepDetector, WithoutACalibrationItStaysOffUnlessAskedTo) {
  const ShockRun uncalibrated = run_shock(true, false);
  EXPECT_LT(uncalibrated.first_alarm_after_s, 0.0);
  EXPECT_EQ(uncalibrated.flagged_before, 0u);
}

}  // namespace
}  // namespace driftless::est
