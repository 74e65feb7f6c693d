#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "driftless/sim_hal/calibration_truth.hpp"
#include "driftless/sim_hal/world.hpp"
#include "test_helpers.hpp"

namespace driftless::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Sensor outputs, biases and servo angles over 2 s with a flip of each servo.
std::vector<double> run_session(World& world) {
  std::vector<double> out;
  world.set_servo_pulse(0, hal::from_seconds(0.1), test::pulse_for_angle_s(90.0 * kDeg));
  world.set_servo_pulse(1, hal::from_seconds(0.9), test::pulse_for_angle_s(-90.0 * kDeg));
  for (int k = 1; k <= 2000; ++k) {
    const hal::TimeNs t = test::ms(k);
    const ImuAnalog a = world.sample(0, t, 1e-3);
    const ImuAnalog b = world.sample(1, t, 1e-3);
    const TruthSample truth = world.truth();
    for (int axis = 0; axis < 3; ++axis) {
      out.push_back(a.gyro_radps(axis));
      out.push_back(b.accel_mps2(axis));
      out.push_back(truth.gyro_bias_radps[0](axis));
    }
    out.push_back(truth.theta_rad[0]);
    out.push_back(truth.theta_rad[1]);
  }
  return out;
}

bool same_parameters(const SensorErrorParameters& a, const SensorErrorParameters& b) {
  return a.gyro.scale_misalignment == b.gyro.scale_misalignment &&
         a.accel.scale_misalignment == b.accel.scale_misalignment && a.g_sensitivity == b.g_sensitivity &&
         a.gyro.turn_on_bias == b.gyro.turn_on_bias && a.accel.turn_on_bias == b.accel.turn_on_bias &&
         a.gyro.temp_linear == b.gyro.temp_linear;
}

TEST(SimPhysicsUnitSeed, OneUnitSeedIsOneUnitWhateverTheRunSeed) {
  const WorldConfig config;
  World calibration_run(config, 11, 500);
  World lab_run(config, 12, 500);
  World other_unit(config, 11, 501);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(same_parameters(calibration_run.error_parameters(i), lab_run.error_parameters(i)));
    EXPECT_FALSE(same_parameters(calibration_run.error_parameters(i), other_unit.error_parameters(i)));
    for (double end : {-90.0 * kDeg, 90.0 * kDeg}) {
      EXPECT_EQ(calibration_run.servo(i).endpoint_offset_rad(end), lab_run.servo(i).endpoint_offset_rad(end));
      EXPECT_NE(calibration_run.servo(i).endpoint_offset_rad(end), other_unit.servo(i).endpoint_offset_rad(end));
    }
  }
  // Same unit, different noise, in-run walk and move repeatability.
  const std::vector<double> a = run_session(calibration_run);
  const std::vector<double> b = run_session(lab_run);
  std::size_t equal_outputs = 0;
  for (std::size_t k = 0; k < a.size(); ++k) equal_outputs += (k % 11 < 9) && a[k] == b[k];
  EXPECT_EQ(equal_outputs, 0U);
  const double settled_0 = a[a.size() - 2];
  EXPECT_NE(settled_0, b[b.size() - 2]);  // repeatability differs per move
  EXPECT_NEAR(settled_0, b[b.size() - 2], 2.0 * 0.2 * kDeg + 1e-6);  // but only by it
}

TEST(SimPhysicsUnitSeed, UnitSeedEqualToTheRunSeedChangesNothing) {
  WorldConfig config;
  config.motion = FlightMotion{};
  World single(config, 77);
  World split(config, 77, 77);
  EXPECT_EQ(run_session(single), run_session(split));
}

TEST(SimPhysicsUnitSeed, WithoutAUnitSeedTheRunSeedDrawsTheUnit) {
  const WorldConfig config;
  World first(config, 3);
  World second(config, 4);
  EXPECT_FALSE(same_parameters(first.error_parameters(0), second.error_parameters(0)));
  EXPECT_NE(first.servo(0).endpoint_offset_rad(90.0 * kDeg), second.servo(0).endpoint_offset_rad(90.0 * kDeg));
}

TEST(SimPhysicsCalibrationTruth, ServosSettleWhereTheTruthSaysPlusTheMovesRepeatability) {
  WorldConfig config;
  config.effects.vibration_coupling = false;
  World world(config, 21, 8);
  const UnitCalibrationTruth truth = calibration_truth(world);
  for (int i = 0; i < 2; ++i) {
    const SensorCalibrationTruth& s = truth.sensor[static_cast<std::size_t>(i)];
    EXPECT_DOUBLE_EQ(s.commanded_angle_rad[0], -90.0 * kDeg);
    EXPECT_DOUBLE_EQ(s.commanded_angle_rad[1], 90.0 * kDeg);
    EXPECT_EQ(s.accel_scale_misalignment, world.error_parameters(i).accel.scale_misalignment);
    EXPECT_EQ(s.gyro_scale_misalignment, world.error_parameters(i).gyro.scale_misalignment);
    EXPECT_EQ(s.g_sensitivity, world.error_parameters(i).g_sensitivity);
    EXPECT_NE(s.accel_scale_misalignment, Eigen::Matrix3d::Identity());
    EXPECT_NE(s.g_sensitivity, Eigen::Matrix3d::Zero());
    EXPECT_EQ(s.mounting, Eigen::Matrix3d::Identity());
  }
  EXPECT_EQ(truth.sensor[0].servo_axis_b, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(truth.sensor[1].servo_axis_b, Eigen::Vector3d::UnitX());

  for (int end = 0; end < 2; ++end) {
    const double commanded = end == 0 ? -90.0 * kDeg : 90.0 * kDeg;
    const hal::TimeNs start = world.now() + test::ms(1);
    world.set_servo_pulse(0, start, test::pulse_for_angle_s(commanded));
    world.set_servo_pulse(1, start, test::pulse_for_angle_s(commanded));
    world.advance_to(start + hal::from_seconds(2.0));
    for (int i = 0; i < 2; ++i) {
      const SensorCalibrationTruth& s = truth.sensor[static_cast<std::size_t>(i)];
      const auto e = static_cast<std::size_t>(end);
      const double repeatability = world.servo(i).last_repeatability_error_rad();
      EXPECT_NEAR(world.truth().theta_rad[i], s.settled_angle_rad[e] + repeatability, 1e-7) << i << end;
      // Where it lands on average for this pulse: the move's repeatability error taken out.
      EXPECT_NEAR(world.truth().theta_mean_landing_rad[i], s.settled_angle_rad[e], 1e-7) << i << end;
      EXPECT_NEAR(world.truth().theta_rad[i] - world.truth().theta_mean_landing_rad[i], repeatability, 1e-7) << i << end;
      EXPECT_NE(s.settled_angle_rad[e], commanded);
      EXPECT_NEAR(s.settled_angle_rad[e], commanded, 1.5 * kDeg);
      const Eigen::AngleAxisd apart(Eigen::Matrix3d(world.sensor_to_body(i).transpose() * s.sensor_to_body_at_end[e]));
      EXPECT_NEAR(apart.angle(), std::abs(repeatability), 1e-7);
    }
  }
}

TEST(SimPhysicsCalibrationTruth, SamplesObeyTheTrueScaleMatrices) {
  WorldConfig config;
  config.effects.vibration_coupling = false;
  config.motion = TurntableMotion{0.3, -0.2, 0.5, Eigen::Vector3d(1.0, 2.0, -1.0), 0.5};
  World world(config, 2, 9);
  const UnitCalibrationTruth truth = calibration_truth(world);
  Eigen::Vector3d gyro_residual = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_residual = Eigen::Vector3d::Zero();
  constexpr int kSamples = 4000;
  const SensorCalibrationTruth& s = truth.sensor[1];
  const TruthSample first = world.truth();
  for (int k = 1; k <= kSamples; ++k) {
    const ImuAnalog out = world.sample(1, test::ms(k), 1e-3);
    const TruthSample t = world.truth();
    gyro_residual += out.gyro_radps - s.gyro_scale_misalignment * t.omega_s_radps[1] - t.gyro_bias_radps[1];
    accel_residual += out.accel_mps2 - s.accel_scale_misalignment * t.specific_force_s_mps2[1] - t.accel_bias_mps2[1];
  }
  // What remains is white noise: σ/√N with σ = N_d/√dt (0.005 °/s/√Hz, 400 µg/√Hz), 4σ per axis.
  const double n = std::sqrt(static_cast<double>(kSamples));
  EXPECT_LT((gyro_residual / kSamples).norm(), 4.0 * std::sqrt(3.0) * 0.005 * kDeg / std::sqrt(1e-3) / n);
  EXPECT_LT((accel_residual / kSamples).norm(), 4.0 * std::sqrt(3.0) * 400e-6 * 9.80665 / std::sqrt(1e-3) / n);
  // The table turned the sensor's own specific force by 2 rad in 4 s; the gyro bias moved by
  // G times that change (the in-run walk adds far less than the tolerance in 4 s).
  const TruthSample last = world.truth();
  const Eigen::Vector3d force_change = last.specific_force_s_mps2[1] - first.specific_force_s_mps2[1];
  const Eigen::Vector3d bias_change = last.gyro_bias_radps[1] - first.gyro_bias_radps[1];
  ASSERT_GT(force_change.norm(), 5.0);
  EXPECT_GT(bias_change.norm(), 1e-4);
  EXPECT_LT((bias_change - s.g_sensitivity * force_change).norm(), 2e-5);
}

}  // namespace
}  // namespace driftless::sim
