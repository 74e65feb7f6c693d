// The landing-angle states: each servo move lands somewhere new (repeatability), the accelerometer
// filter estimates where, and both signals are de-rotated with that estimate.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "driftless/estimator/bias_filter.hpp"
#include "driftless/estimator/estimator.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

using test::SyntheticUnit;
using test::test_config;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMg = 9.80665e-3;

// `specific_force`: level (gravity along the first servo's axis, so only the second servo's
// landing turns it) or tilted (gravity across both axes, both landings observable).
SyntheticUnit unit_with_landings(double landing_spread_rad, double landing_sigma_rad, bool tilted) {
  SyntheticUnit unit;
  unit.config = test_config();
  unit.config.geometry.landing_sigma_rad = landing_sigma_rad;
  // Landings are estimated about calibrated end points: here the nominal ones, exactly right.
  for (int i = 0; i < 2; ++i) {
    EndpointCalibration ends;
    for (std::size_t e = 0; e < 2; ++e) ends.sensor_to_body[e] = unit.rotation(i, ends.angle_rad[e]);
    unit.config.geometry.endpoints[static_cast<std::size_t>(i)] = ends;
  }
  unit.specific_force = (tilted ? Eigen::Vector3d(3.0, -2.0, 9.0) : Eigen::Vector3d(0.01, -0.02, 1.0)).normalized() * 9.80665;
  unit.landing_spread_rad = landing_spread_rad;
  return unit;
}

constexpr double kSpread = 0.2 * kDeg;
const double kSigma = kSpread / std::sqrt(3.0);
constexpr double kWindowS = 20.0;

struct RunResult {
  // RMS over the kWindowS windows after `settled_s` of each window's mean accelerometer output error.
  double accel_output_error_mps2 = 0.0;
  int landings_checked = 0;
  int landings_outside_3_sigma = 0;
  std::array<double, 2> sigma_sum_rad{};  // of each servo's landing σ at the end of its dwells
  std::array<double, 2> mean_sigma_rad() const {
    const double n = landings_checked / 2.0;
    return {sigma_sum_rad[0] / n, sigma_sum_rad[1] / n};
  }
};

// Runs `seconds`; after `settled_s` scores the combined accelerometer output in kWindowS windows
// and, on the last sample of every dwell, each landing estimate against its truth.
template <typename Scalar>
RunResult run(SyntheticUnit& unit, double seconds, double settled_s = 60.0) {
  Estimator<Scalar> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  const auto steps = static_cast<long>(seconds / dt);
  const auto window = static_cast<long>(kWindowS / dt);
  RunResult result;
  Eigen::Vector3d window_sum = Eigen::Vector3d::Zero();
  double squares = 0.0;
  long windows = 0;
  long in_window = 0;
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const auto& out = estimator.step(est::cast_sample<Scalar>(unit.sample(t, dt)));
    if (t >= settled_s) {
      window_sum += out.accel_mps2.template cast<double>() - unit.specific_force;
      if (++in_window == window) {
        squares += (window_sum / static_cast<double>(window)).squaredNorm();
        ++windows;
        window_sum.setZero();
        in_window = 0;
      }
    }
    const bool last_of_dwell = schedule_at(unit.config.schedule, t + dt).phase_index != schedule_at(unit.config.schedule, t).phase_index;
    if (t < settled_s || !last_of_dwell || !out.settled[0] || !out.settled[1]) continue;
    for (int i = 0; i < 2; ++i) {
      const double error = static_cast<double>(estimator.accel_filter().landing_angle(i)) - unit.landing_rad[static_cast<std::size_t>(i)];
      const double sigma = static_cast<double>(estimator.accel_filter().landing_sigma(i));
      ++result.landings_checked;
      result.sigma_sum_rad[static_cast<std::size_t>(i)] += sigma;
      if (std::abs(error) > 3.0 * sigma) ++result.landings_outside_3_sigma;
    }
  }
  result.accel_output_error_mps2 = std::sqrt(squares / static_cast<double>(windows));
  return result;
}

TEST(EstimatorLandingAngles, EachLandingIsFoundWithinItsSigma) {
  for (const bool tilted : {false, true}) {
    SyntheticUnit unit = unit_with_landings(kSpread, kSigma, tilted);
    const RunResult r = run<double>(unit, 600.0);
    ASSERT_GT(r.landings_checked, 400);
    // 3σ holds for 99.7 % of Gaussian errors; a few per cent outside would mean an overconfident σ.
    EXPECT_LE(r.landings_outside_3_sigma, r.landings_checked / 50)
        << r.landings_outside_3_sigma << " of " << r.landings_checked << (tilted ? " tilted" : " level");
    // And found, not just covered by the prior: a dwell narrows each landing as far as gravity
    // turns with it. Servo 2 turns ~9 m/s² of it either way; tilted, servo 1 only 3.6 m/s² (σ ≈ 0.6
    // of the spread in a 1.5 s dwell at 50 Hz); level, servo 1 turns about gravity: nothing to see.
    const std::array<double, 2> sigma = r.mean_sigma_rad();
    EXPECT_LT(sigma[1], kSigma / 3.0) << (tilted ? "tilted" : "level");
    if (tilted) EXPECT_LT(sigma[0], 0.75 * kSigma);
    else EXPECT_GT(sigma[0], 0.9 * kSigma);
  }
}

// Level, servo 1 turns about gravity, so its landing is invisible to the accelerometers; while the
// unit rolls, the gyro difference carries it as δ1·(u1 × ω). With geometry.landing_from_gyro the
// landing is found there, within its σ; without it, it stays at the prior.
TEST(EstimatorLandingAngles, TheGyrosFindALandingTheAccelerometersCannotSeeWhileTheUnitTurns) {
  for (const bool from_gyro : {false, true}) {
    SyntheticUnit unit = unit_with_landings(kSpread, kSigma, false);
    unit.body_rate = Eigen::Vector3d(0.08, -0.03, 0.02);  // ~5 °/s, mostly across servo 1's axis
    unit.config.geometry.landing_from_gyro = from_gyro;
    const RunResult r = run<double>(unit, 600.0);
    ASSERT_GT(r.landings_checked, 400);
    EXPECT_LE(r.landings_outside_3_sigma, r.landings_checked / 50)
        << r.landings_outside_3_sigma << " of " << r.landings_checked << (from_gyro ? " from gyro" : "");
    const std::array<double, 2> sigma = r.mean_sigma_rad();
    if (from_gyro) {
      EXPECT_LT(sigma[0], 0.75 * kSigma) << sigma[0] / kSigma;
    } else {
      EXPECT_GT(sigma[0], 0.9 * kSigma) << sigma[0] / kSigma;
    }
  }
}

TEST(EstimatorLandingAngles, RemoveMostOfWhatTheLandingsLeaveInTheAccelerometerOutput) {
  // ±0.2° per move is ±3.4 mg of gravity turned into the sensor that moved. What remains with the
  // estimates is the filter's own noise (~0.12 mg in these 20 s windows without any landing error)
  // and what a landing cannot tell apart from a bias (estimator.md, "Landing angles").
  SyntheticUnit blind = unit_with_landings(kSpread, 0.0, false);
  SyntheticUnit seeing = unit_with_landings(kSpread, kSigma, false);
  const RunResult without = run<double>(blind, 900.0);
  const RunResult with = run<double>(seeing, 900.0);
  EXPECT_GT(without.accel_output_error_mps2, 0.35 * kMg) << without.accel_output_error_mps2 / kMg << " mg";
  EXPECT_LT(with.accel_output_error_mps2, 0.22 * kMg) << with.accel_output_error_mps2 / kMg << " mg";
  EXPECT_LT(with.accel_output_error_mps2, 0.5 * without.accel_output_error_mps2);
}

TEST(EstimatorLandingAngles, AccelerometerBiasesStayWithinTheirSigma) {
  SyntheticUnit unit = unit_with_landings(kSpread, kSigma, true);
  Estimator<double> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  for (long k = 0; k < static_cast<long>(900.0 / dt); ++k) estimator.step(unit.sample(static_cast<double>(k) * dt, dt));
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d error = estimator.accel_filter().bias(i) - unit.accel_bias[static_cast<std::size_t>(i)];
    const Eigen::Vector3d sigma = estimator.accel_filter().sigma(i);
    for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(error(a)), 3.0 * sigma(a)) << "sensor " << i + 1 << " axis " << a;
  }
}

TEST(EstimatorLandingAngles, FloatBuildFindsTheLandingsToo) {
  SyntheticUnit unit = unit_with_landings(kSpread, kSigma, false);
  const RunResult r = run<float>(unit, 900.0);
  ASSERT_GT(r.landings_checked, 400);
  EXPECT_LE(r.landings_outside_3_sigma, r.landings_checked / 50);
  EXPECT_LT(r.accel_output_error_mps2, 0.22 * kMg) << r.accel_output_error_mps2 / kMg << " mg";
}

TEST(EstimatorLandingAngles, AMoveForgetsTheLandingBeforeIt) {
  BiasFilterConfig config;
  const double sigma = 0.1 * kDeg;
  BiasFilter<double> filter(config, 0.005, {sigma, sigma});
  ASSERT_TRUE(filter.has_landing_angles());
  // One sample that sees landing 1 strongly: δ̂1 moves and becomes correlated with the biases.
  BiasFilter<double>::LandingColumns columns = BiasFilter<double>::LandingColumns::Zero();
  columns.col(0) = Eigen::Vector3d(0.0, 9.8, 0.0);
  filter.update(Eigen::Vector3d(0.0, 0.01, 0.0), Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity(), columns);
  EXPECT_NE(filter.landing_angle(0), 0.0);
  EXPECT_LT(filter.landing_sigma(0), sigma);
  const Eigen::Vector3d bias_before = filter.bias(0);
  filter.renew_landing(0);
  EXPECT_EQ(filter.landing_angle(0), 0.0);
  EXPECT_DOUBLE_EQ(filter.landing_sigma(0), sigma);
  // The biases keep what they learnt; only the landing starts over.
  EXPECT_EQ(filter.bias(0), bias_before);
}

TEST(EstimatorLandingAngles, OnlyCalibratedEndPointsGetLandingEstimates) {
  SyntheticUnit calibrated = unit_with_landings(kSpread, kSigma, false);
  EXPECT_EQ(landing_sigma_in_use(calibrated.config), (std::array<double, 2>{kSigma, kSigma}));
  EXPECT_TRUE(Estimator<double>(calibrated.config).accel_filter().has_landing_angles());
  EstimatorConfig uncalibrated = calibrated.config;
  uncalibrated.geometry.endpoints[1].reset();
  EXPECT_EQ(landing_sigma_in_use(uncalibrated), (std::array<double, 2>{0.0, 0.0}));
  EXPECT_FALSE(Estimator<double>(uncalibrated).accel_filter().has_landing_angles());
  // The gyro filter never has them: the accelerometers see a landing through gravity.
  EXPECT_FALSE(Estimator<double>(calibrated.config).gyro_filter().has_landing_angles());
}

TEST(EstimatorLandingAngles, TheCalibrationsMeasuredSpreadReplacesTheConfiguredOne) {
  SyntheticUnit unit = unit_with_landings(kSpread, kSigma, false);
  Calibration calibration;
  calibration.endpoints = unit.config.geometry.endpoints;
  calibration.landing_sigma_rad = {0.05 * kDeg, std::nullopt};
  apply_calibration(calibration, unit.config);
  EXPECT_EQ(landing_sigma_in_use(unit.config), (std::array<double, 2>{0.05 * kDeg, kSigma}));
  // The configuration's 0 turns the estimates off whatever the calibration measured.
  unit.config.geometry.landing_sigma_rad = 0.0;
  EXPECT_EQ(landing_sigma_in_use(unit.config), (std::array<double, 2>{0.0, 0.0}));
  EXPECT_FALSE(Estimator<double>(unit.config).accel_filter().has_landing_angles());
  unit.config.geometry.landing_sigma_rad = kSigma;
  calibration.landing_sigma_rad[1] = 5.0 * kDeg;
  apply_calibration(calibration, unit.config);
  EXPECT_FALSE(validate(unit.config).empty());
}

TEST(EstimatorLandingAngles, WithoutALandingSigmaThereAreNoLandingStates) {
  BiasFilter<double> filter(BiasFilterConfig{}, 0.005);
  EXPECT_FALSE(filter.has_landing_angles());
  filter.renew_landing(1);
  EXPECT_EQ(filter.landing_angle(1), 0.0);
  EXPECT_EQ(filter.landing_sigma(1), 0.0);
}

}  // namespace
}  // namespace driftless::est
