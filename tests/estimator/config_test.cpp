#include <gtest/gtest.h>

#include <algorithm>

#include "driftless/estimator/estimator_config.hpp"

namespace driftless::est {
namespace {

bool names_field(const std::vector<ConfigError>& errors, const std::string& field) {
  return std::any_of(errors.begin(), errors.end(), [&](const ConfigError& e) { return e.field == field; });
}

TEST(EstimatorConfig, DefaultsAreValidAndFullyObservable) {
  const EstimatorConfig c;
  EXPECT_TRUE(validate(c).empty());
  EXPECT_EQ(observability_rank(c.geometry, c.schedule.amplitude_rad), 6);
}

TEST(EstimatorConfig, ParallelAxesAreUnobservableAndRejected) {
  EstimatorConfig c;
  c.geometry.axis[1] = Eigen::Vector3d::UnitZ();
  EXPECT_EQ(observability_rank(c.geometry, c.schedule.amplitude_rad), 5);
  EXPECT_TRUE(names_field(validate(c), "geometry.axis2"));
  c.geometry.axis[1] = -Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(names_field(validate(c), "geometry.axis2"));
}

TEST(EstimatorConfig, NonOrthogonalButNonParallelAxesStayObservable) {
  EstimatorConfig c;
  c.geometry.axis[1] = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  EXPECT_EQ(observability_rank(c.geometry, c.schedule.amplitude_rad), 6);
  EXPECT_TRUE(validate(c).empty());
}

TEST(EstimatorConfig, EachBadFieldIsNamed) {
  EstimatorConfig c;
  c.geometry.axis[0] = Eigen::Vector3d(0.0, 0.0, 2.0);
  EXPECT_TRUE(names_field(validate(c), "geometry.axis1"));

  c = EstimatorConfig{};
  c.schedule.dwell_s = 0.5;  // shorter than settle_s = 1.0
  EXPECT_TRUE(names_field(validate(c), "schedule.dwell_s"));

  c = EstimatorConfig{};
  c.schedule.settle_s = 0.2;  // shorter than transit_s = 0.5
  EXPECT_TRUE(names_field(validate(c), "schedule.settle_s"));

  c = EstimatorConfig{};
  c.schedule.transit_s = -1.0;
  EXPECT_TRUE(names_field(validate(c), "schedule.transit_s"));

  c = EstimatorConfig{};
  c.gyro.noise_density[1] = 0.0;
  EXPECT_TRUE(names_field(validate(c), "gyro.noise_density2"));

  c = EstimatorConfig{};
  c.accel.noise_density[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(names_field(validate(c), "accel.noise_density1"));

  c = EstimatorConfig{};
  c.sample_rate_hz = 0.0;
  EXPECT_TRUE(names_field(validate(c), "sample_rate_hz"));

  c = EstimatorConfig{};
  c.geometry.mounting[1] = Eigen::Matrix3d::Identity() * 2.0;
  EXPECT_TRUE(names_field(validate(c), "geometry.mounting2"));

  c = EstimatorConfig{};
  c.sensor_calibration[0].gyro_scale_misalignment.setZero();
  EXPECT_TRUE(names_field(validate(c), "calibration.sensor1.gyro_scale_misalignment"));

  c = EstimatorConfig{};
  c.sensor_calibration[1].gyro_g_sensitivity(2, 0) = 0.5;  // °/s per g mistaken for s
  EXPECT_TRUE(names_field(validate(c), "calibration.sensor2.gyro_g_sensitivity_s"));

  c = EstimatorConfig{};
  c.geometry.endpoints[1] = EndpointCalibration{};
  c.geometry.endpoints[1]->sensor_to_body[kPlusEnd] *= 1.01;
  EXPECT_TRUE(names_field(validate(c), "calibration.servo2.plus_sensor_to_body"));
  c.geometry.endpoints[1] = EndpointCalibration{};
  c.geometry.endpoints[1]->angle_rad[kMinusEnd] = 0.3;
  EXPECT_TRUE(names_field(validate(c), "calibration.servo2.minus_angle_rad"));
}

}  // namespace
}  // namespace driftless::est
