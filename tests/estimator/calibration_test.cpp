// The estimator with a calibration: a unit whose sensors have scale/misalignment, g-sensitivity
// and servo end-point errors is corrected back to the true input once the calibration of those
// very errors is loaded, and is far off without it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "driftless/estimator/calibration.hpp"
#include "driftless/estimator/estimator.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDph = kDeg / 3600.0;

Eigen::Matrix3d small_rotation(const Eigen::Vector3d& v) {
  return Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
}

// Two sensors with datasheet-sized errors; each servo stops 1–1.5° off at each end and its axis is tilted.
struct ErroredUnit {
  EstimatorConfig config = test::test_config();
  std::array<PhysicalSensorParameters, 2> physical;
  std::array<Eigen::Vector3d, 2> gyro_bias{Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(-0.015, 0.025, 0.005)};
  std::array<Eigen::Vector3d, 2> accel_bias{Eigen::Vector3d(0.3, -0.4, 0.5), Eigen::Vector3d(-0.2, 0.6, -0.1)};
  Eigen::Vector3d body_rate{1e-5, -3e-5, 4e-5};
  Eigen::Vector3d specific_force{0.3, -0.2, 9.79};

  ErroredUnit() {
    const double g_sens = 0.1 * kDeg / 9.80665;  // 0.1 °/s per g
    Eigen::Matrix3d c;
    c << 1.02, 0.012, -0.008, 0.005, 0.975, 0.015, -0.011, 0.007, 1.01;
    physical[0].accel_scale_misalignment = c;
    c << 0.97, -0.02, 0.01, 0.015, 1.03, -0.012, 0.018, -0.006, 0.99;
    physical[1].accel_scale_misalignment = c;
    c << 1.03, 0.02, -0.01, -0.015, 0.98, 0.01, 0.012, -0.02, 1.02;
    physical[0].gyro_scale_misalignment = c;
    c << 0.98, 0.01, 0.02, -0.01, 1.02, -0.015, 0.005, 0.01, 0.97;
    physical[1].gyro_scale_misalignment = c;
    physical[0].gyro_g_sensitivity << g_sens, -0.5 * g_sens, 0.3 * g_sens, 0.2 * g_sens, -g_sens, 0.4 * g_sens, -0.6 * g_sens,
        0.1 * g_sens, 0.8 * g_sens;
    physical[1].gyro_g_sensitivity = -0.7 * physical[0].gyro_g_sensitivity.transpose();
    const std::array<std::array<double, 2>, 2> end_error_deg{{{1.2, -1.4}, {-1.1, 1.5}}};
    const std::array<Eigen::Vector3d, 2> axis_tilt{Eigen::Vector3d(0.004, -0.006, 0.0), Eigen::Vector3d(0.0, 0.005, 0.003)};
    for (std::size_t i = 0; i < 2; ++i) {
      const Eigen::Vector3d axis = small_rotation(axis_tilt[i]) * config.geometry.axis[i];
      for (std::size_t e = 0; e < 2; ++e) {
        const double commanded = (e == kPlusEnd ? 1.0 : -1.0) * config.schedule.amplitude_rad;
        physical[i].endpoints.angle_rad[e] = commanded;
        physical[i].endpoints.sensor_to_body[e] =
            Eigen::AngleAxisd(commanded + end_error_deg[i][e] * kDeg, axis).toRotationMatrix() * config.geometry.mounting[i];
      }
    }
  }

  DualImuSample sample(double t) const {
    const ScheduleState state = schedule_at(config.schedule, t);
    DualImuSample s;
    s.t_s = t;
    for (std::size_t i = 0; i < 2; ++i) {
      s.command_rad[i] = state.command_rad[i];
      // Between the ends (transits) the tests do not care; the end matching the command's sign.
      const std::size_t e = state.command_rad[i] >= 0.0 ? kPlusEnd : kMinusEnd;
      const Eigen::Matrix3d r = physical[i].endpoints.sensor_to_body[e];
      const Eigen::Vector3d f_s = r.transpose() * specific_force;
      s.accel_mps2[i] = physical[i].accel_scale_misalignment * f_s + accel_bias[i];
      s.gyro_radps[i] = physical[i].gyro_scale_misalignment * (r.transpose() * body_rate) + gyro_bias[i] +
                        physical[i].gyro_g_sensitivity * f_s;
    }
    return s;
  }

  Calibration true_calibration() const {
    Calibration c;
    for (int i = 0; i < 2; ++i) set_in_symmetric_gauge(physical[static_cast<std::size_t>(i)], i, c);
    c.id = calibration_id(c);
    return c;
  }
};

struct Errors {
  double gyro_dph = 0.0;
  double accel_mg = 0.0;
};

// Worst error of the combined output over the last 60 s of a noise-free run.
Errors run(const ErroredUnit& unit, const EstimatorConfig& config, double seconds) {
  Estimator<double> estimator(config);
  const double dt = 1.0 / config.sample_rate_hz;
  Errors worst;
  for (int k = 0; k * dt < seconds; ++k) {
    const double t = k * dt;
    const EstimatorOutput& out = estimator.step(unit.sample(t));
    if (t < seconds - 60.0 || !(out.settled[0] && out.settled[1])) continue;
    worst.gyro_dph = std::max(worst.gyro_dph, (out.gyro_radps - unit.body_rate).norm() / kDph);
    worst.accel_mg = std::max(worst.accel_mg, (out.accel_mps2 - unit.specific_force).norm() / 9.80665e-3);
  }
  return worst;
}

TEST(EstimatorCalibration, TheCalibrationOfTheUnitsOwnErrorsRemovesThem) {
  const ErroredUnit unit;
  EstimatorConfig calibrated = unit.config;
  apply_calibration(unit.true_calibration(), calibrated);
  ASSERT_TRUE(validate(calibrated).empty());
  const Errors with = run(unit, calibrated, 400.0);
  const Errors without = run(unit, unit.config, 400.0);
  // Noise-free data: what is left is the filter's convergence, far below a degree per hour.
  EXPECT_LT(with.gyro_dph, 0.05);
  EXPECT_LT(with.accel_mg, 0.01);
  // Uncalibrated, the same errors leave tens of °/h and tens of mg.
  EXPECT_GT(without.gyro_dph, 30.0);
  EXPECT_GT(without.accel_mg, 5.0);
}

TEST(EstimatorCalibration, FloatBuildAppliesTheSameCalibration) {
  const ErroredUnit unit;
  EstimatorConfig calibrated = unit.config;
  apply_calibration(unit.true_calibration(), calibrated);
  Estimator<double> in_double(calibrated);
  Estimator<float> in_float(calibrated);
  const double dt = 1.0 / calibrated.sample_rate_hz;
  double worst_dph = 0.0, worst_mg = 0.0;
  for (int k = 0; k * dt < 200.0; ++k) {
    const DualImuSample s = unit.sample(k * dt);
    const EstimatorOutput& d = in_double.step(s);
    const EstimatorOutputT<float>& f = in_float.step(est::cast_sample<float>(s));
    if (k * dt < 100.0 || !(d.settled[0] && d.settled[1])) continue;
    worst_dph = std::max(worst_dph, (f.gyro_radps.cast<double>() - d.gyro_radps).norm() / kDph);
    worst_mg = std::max(worst_mg, (f.accel_mps2.cast<double>() - d.accel_mps2).norm() / 9.80665e-3);
  }
  // float carries ~7 digits of 9.8 m/s² and of ±20 °/s biases: a few µg and a few hundredths of °/h.
  EXPECT_LT(worst_dph, 0.5);
  EXPECT_LT(worst_mg, 0.05);
  EXPECT_GT(worst_dph, 0.0);  // they are different computations
}

TEST(EstimatorCalibration, EachPartOfTheCalibrationIsNeeded) {
  const ErroredUnit unit;
  const Calibration full = unit.true_calibration();
  Calibration no_g_sensitivity = full;
  for (auto& s : no_g_sensitivity.sensors) s.gyro_g_sensitivity.setZero();
  Calibration nominal_ends = full;
  nominal_ends.endpoints = {};
  EstimatorConfig a = unit.config, b = unit.config;
  apply_calibration(no_g_sensitivity, a);
  apply_calibration(nominal_ends, b);
  EXPECT_GT(run(unit, a, 400.0).gyro_dph, 30.0);
  EXPECT_GT(run(unit, b, 400.0).accel_mg, 5.0);
}

TEST(EstimatorCalibration, SymmetricGaugeDescribesTheSameMeasurements) {
  const ErroredUnit unit;
  const Calibration c = unit.true_calibration();
  for (std::size_t i = 0; i < 2; ++i) {
    const SensorCalibration& s = c.sensors[i];
    EXPECT_LT((s.accel_scale_misalignment - s.accel_scale_misalignment.transpose()).norm(), 1e-12);
    for (std::size_t e = 0; e < 2; ++e) {
      const Eigen::Matrix3d& r_true = unit.physical[i].endpoints.sensor_to_body[e];
      const Eigen::Matrix3d& r_gauge = c.endpoints[i]->sensor_to_body[e];
      EXPECT_LT((r_gauge.transpose() * r_gauge - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_LT((s.accel_scale_misalignment * r_gauge.transpose() -
                 unit.physical[i].accel_scale_misalignment * r_true.transpose()).norm(), 1e-12);
      EXPECT_LT((s.gyro_scale_misalignment * r_gauge.transpose() -
                 unit.physical[i].gyro_scale_misalignment * r_true.transpose()).norm(), 1e-12);
      EXPECT_LT((s.gyro_g_sensitivity * r_gauge.transpose() - unit.physical[i].gyro_g_sensitivity * r_true.transpose()).norm(),
                1e-15);
    }
  }
}

TEST(EstimatorCalibration, EndPointRotationFollowsASmallChangeOfAngle) {
  Geometry g;
  EndpointCalibration ends;
  ends.angle_rad = {-1.5700, 1.5720};
  ends.sensor_to_body[kMinusEnd] = Eigen::AngleAxisd(-1.55, Eigen::Vector3d(0.01, 0.0, 1.0).normalized()).toRotationMatrix();
  ends.sensor_to_body[kPlusEnd] = Eigen::AngleAxisd(1.59, Eigen::Vector3d(0.0, 0.02, 1.0).normalized()).toRotationMatrix();
  g.endpoints[0] = ends;
  EXPECT_LT((sensor_to_body<double>(g, 0, 1.5720) - ends.sensor_to_body[kPlusEnd]).norm(), 1e-15);
  EXPECT_LT((sensor_to_body<double>(g, 0, -1.5700) - ends.sensor_to_body[kMinusEnd]).norm(), 1e-15);
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(0.003, g.axis[0]).toRotationMatrix() * ends.sensor_to_body[kPlusEnd];
  EXPECT_LT((sensor_to_body<double>(g, 0, 1.5750) - turned).norm(), 1e-12);
  // Sensor 2 has no calibrated end points: nominal.
  EXPECT_LT((sensor_to_body<double>(g, 1, 0.4) - Eigen::AngleAxisd(0.4, g.axis[1]).toRotationMatrix()).norm(), 1e-12);
}

TEST(EstimatorCalibration, IdentifierChangesWithEveryParameterAndIsNeverZero) {
  const ErroredUnit unit;
  const Calibration base = unit.true_calibration();
  const std::uint32_t id = calibration_id(base);
  EXPECT_NE(id, 0u);
  EXPECT_EQ(id, calibration_id(base));
  Calibration changed = base;
  changed.sensors[1].gyro_g_sensitivity(2, 2) += 1e-12;
  EXPECT_NE(calibration_id(changed), id);
  changed = base;
  changed.endpoints[0]->angle_rad[kPlusEnd] += 1e-9;
  EXPECT_NE(calibration_id(changed), id);
  changed = base;
  changed.endpoints[1].reset();
  EXPECT_NE(calibration_id(changed), id);
  EXPECT_NE(calibration_id(Calibration{}), 0u);
}

}  // namespace
}  // namespace driftless::est
