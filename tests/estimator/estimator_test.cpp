#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "driftless/estimator/estimator.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

using test::SyntheticUnit;
using test::test_config;

TEST(EstimatorCombinedOutput, FlagsFollowTheSchedule) {
  SyntheticUnit unit;
  unit.config = test_config();
  Estimator<double> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  const auto steps = static_cast<long>(20.0 / dt);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const EstimatorOutput& out = estimator.step(unit.sample(t, dt));
    const ScheduleState s = schedule_at(unit.config.schedule, t);
    const bool both = s.settled[0] && s.settled[1];
    EXPECT_EQ(static_cast<bool>(out.flags & output_flags::filter_updated), both) << "t=" << t;
    if (!s.settled[0] && !s.settled[1]) {
      EXPECT_TRUE(out.flags & output_flags::degraded);
      EXPECT_TRUE(out.flags & output_flags::sensor1_used);
      EXPECT_TRUE(out.flags & output_flags::sensor2_used);
    } else {
      EXPECT_FALSE(out.flags & output_flags::degraded);
      EXPECT_EQ(static_cast<bool>(out.flags & output_flags::sensor1_used), s.settled[0]) << "t=" << t;
      EXPECT_EQ(static_cast<bool>(out.flags & output_flags::sensor2_used), s.settled[1]) << "t=" << t;
    }
  }
}

TEST(EstimatorCombinedOutput, IsMeanOfSettledOrTheOtherAloneDuringTransit) {
  SyntheticUnit unit;
  unit.config = test_config();
  Estimator<double> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  int checked_single = 0;
  int checked_mean = 0;
  for (long k = 0; k < static_cast<long>(20.0 / dt); ++k) {
    const EstimatorOutput& out = estimator.step(unit.sample(static_cast<double>(k) * dt, dt));
    if (out.settled[0] && out.settled[1]) {
      EXPECT_EQ(out.gyro_radps, 0.5 * (out.sensor_gyro_radps[0] + out.sensor_gyro_radps[1]));
      ++checked_mean;
    } else if (out.settled[0] != out.settled[1]) {
      const std::size_t only = out.settled[0] ? 0 : 1;
      EXPECT_EQ(out.gyro_radps, out.sensor_gyro_radps[only]);
      EXPECT_EQ(out.accel_mps2, out.sensor_accel_mps2[only]);
      ++checked_single;
    }
  }
  EXPECT_GT(checked_single, 50);
  EXPECT_GT(checked_mean, 500);
}

TEST(EstimatorCombinedOutput, CorrectedOutputRecoversTheTrueInput) {
  SyntheticUnit unit;
  unit.config = test_config();
  unit.body_rate = Eigen::Vector3d(0.05, -0.02, 0.01);  // a slow turn, well above the biases
  Estimator<double> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  long n = 0;
  for (long k = 0; k < static_cast<long>(900.0 / dt); ++k) {
    const EstimatorOutput& out = estimator.step(unit.sample(static_cast<double>(k) * dt, dt));
    if (static_cast<double>(k) * dt < 600.0) continue;
    gyro_sum += out.gyro_radps;
    accel_sum += out.accel_mps2;
    ++n;
  }
  const Eigen::Vector3d gyro_error = gyro_sum / static_cast<double>(n) - unit.body_rate;
  const Eigen::Vector3d accel_error = accel_sum / static_cast<double>(n) - unit.specific_force;
  // The uncorrected sensors are off by ~1.7 °/s and ~40 mg; corrected, a few °/h and < 0.5 mg remain.
  EXPECT_LT(gyro_error.norm(), 3e-5) << gyro_error.transpose();
  EXPECT_LT(accel_error.norm(), 5e-3) << accel_error.transpose();
}

// Issue 13: the two chips sample up to half a period apart. Under motion that changes within a
// period, readings 10 ms apart differ by more than the biases, and the difference the filters see
// moved with the motion. With the later reading interpolated back to the earlier one's instant,
// the residual of a 1 Hz wobble (0.2 rad/s, 3 m/s^2) falls by a large factor.
TEST(EstimatorSampleAlignment, TheDifferenceIsTakenAtOneInstant) {
  auto bias_error_rms = [](bool align) {
    SyntheticUnit unit;
    unit.config = test_config();
    unit.config.align_sample_instants = align;
    unit.rate_wobble = Eigen::Vector3d(0.2, -0.15, 0.1);
    unit.force_wobble = Eigen::Vector3d(3.0, 2.0, -2.5);
    unit.wobble_hz = 1.0;
    unit.sensor2_offset_s = 0.008;
    Estimator<double> estimator(unit.config);
    const double dt = 1.0 / unit.config.sample_rate_hz;
    double gyro_sq = 0.0;
    double accel_sq = 0.0;
    double output_sq = 0.0;
    long n = 0;
    for (long k = 0; k < static_cast<long>(600.0 / dt); ++k) {
      const double t = static_cast<double>(k) * dt;
      const EstimatorOutput& out = estimator.step(unit.sample(t, dt));
      if (t < 300.0) continue;
      // The output stands for sensor 1's instant t.
      const double wobble = std::sin(2.0 * std::numbers::pi * unit.wobble_hz * t);
      output_sq += (out.gyro_radps - (unit.body_rate + wobble * unit.rate_wobble)).squaredNorm();
      for (int i = 0; i < 2; ++i) {
        const auto s = static_cast<std::size_t>(i);
        gyro_sq += (estimator.gyro_filter().bias(i) - unit.gyro_bias[s]).squaredNorm();
        accel_sq += (estimator.accel_filter().bias(i) - unit.accel_bias[s]).squaredNorm();
      }
      ++n;
    }
    const auto count = static_cast<double>(n);
    return std::array<double, 3>{std::sqrt(gyro_sq / count), std::sqrt(accel_sq / count), std::sqrt(output_sq / count)};
  };
  const std::array<double, 3> aligned = bias_error_rms(true);
  const std::array<double, 3> apart = bias_error_rms(false);
  EXPECT_LT(aligned[0], 0.2 * apart[0]) << "gyro, rad/s: " << aligned[0] << " aligned, " << apart[0] << " apart";
  EXPECT_LT(aligned[1], 0.5 * apart[1]) << "accel, m/s^2: " << aligned[1] << " aligned, " << apart[1] << " apart";
  EXPECT_LT(aligned[2], 0.5 * apart[2]) << "output gyro, rad/s: " << aligned[2] << " aligned, " << apart[2] << " apart";
}

// A recording made before sensor 2's instant was carried has an offset of 0: the estimator must
// give exactly what it gave then.
TEST(EstimatorSampleAlignment, WithoutAnOffsetNothingChanges) {
  SyntheticUnit unit_a;
  SyntheticUnit unit_b;
  unit_a.config = unit_b.config = test_config();
  unit_b.config.align_sample_instants = false;
  unit_a.rate_wobble = unit_b.rate_wobble = Eigen::Vector3d(0.2, -0.15, 0.1);
  unit_a.wobble_hz = unit_b.wobble_hz = 1.0;
  Estimator<double> a(unit_a.config);
  Estimator<double> b(unit_b.config);
  const double dt = 1.0 / unit_a.config.sample_rate_hz;
  for (long k = 0; k < static_cast<long>(60.0 / dt); ++k) {
    const double t = static_cast<double>(k) * dt;
    const EstimatorOutput& out_a = a.step(unit_a.sample(t, dt));
    const EstimatorOutput& out_b = b.step(unit_b.sample(t, dt));
    ASSERT_EQ(out_a.gyro_radps, out_b.gyro_radps) << "t=" << t;
    ASSERT_EQ(out_a.accel_mps2, out_b.accel_mps2) << "t=" << t;
  }
  EXPECT_EQ(a.gyro_filter().bias(1), b.gyro_filter().bias(1));
}

TEST(EstimatorCombinedOutput, TimingAnomaliesAreFlaggedAndCounted) {
  SyntheticUnit unit;
  unit.config = test_config();
  Estimator<double> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  estimator.step(unit.sample(1.0, dt));
  EXPECT_TRUE(estimator.step(unit.sample(1.0, dt)).flags & output_flags::timing_anomaly);  // repeated time stamp
  EXPECT_FALSE(estimator.step(unit.sample(1.0 + dt, dt)).flags & output_flags::timing_anomaly);
  EXPECT_TRUE(estimator.step(unit.sample(3.0, dt)).flags & output_flags::timing_anomaly);  // a gap
  EXPECT_EQ(estimator.timing_anomalies(), 2u);
}

TEST(EstimatorCombinedOutput, ResetForgetsTheBiases) {
  SyntheticUnit unit;
  unit.config = test_config();
  Estimator<double> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  for (long k = 0; k < 5000; ++k) estimator.step(unit.sample(static_cast<double>(k) * dt, dt));
  ASSERT_GT(estimator.gyro_filter().bias(0).norm(), 0.01);
  estimator.reset();
  EXPECT_EQ(estimator.gyro_filter().bias(0).norm(), 0.0);
  EXPECT_DOUBLE_EQ(estimator.gyro_filter().sigma(0).x(), unit.config.gyro.initial_sigma);
}

}  // namespace
}  // namespace driftless::est
