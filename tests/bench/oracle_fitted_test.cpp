// The --oracle-fitted experiment swaps exactly the terms it names, for both sensors, and nothing else.
#include <gtest/gtest.h>

#include <cmath>

#include "oracle_fitted.hpp"

namespace driftless::test {
namespace {

est::Calibration fitted_calibration() {
  est::Calibration c;
  for (std::size_t k = 0; k < 2; ++k) {
    const double v = 1e-3 * static_cast<double>(k + 1);
    c.sensors[k].gyro_g_sensitivity = Eigen::Matrix3d::Constant(v);
    c.sensors[k].gyro_scale_misalignment = Eigen::Matrix3d::Identity() * (1.0 + v);
    c.sensors[k].accel_scale_misalignment = Eigen::Matrix3d::Identity() * (1.0 - v);
  }
  return c;
}

TEST(BenchOracleFitted, TakesOnlyTheNamedTermsFromTheFit) {
  const est::Calibration fitted = fitted_calibration();
  est::EstimatorConfig oracle;
  const est::EstimatorConfig truth = oracle;
  bench::take_fitted_terms({"gyro_g_sensitivity"}, fitted, oracle);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(oracle.sensor_calibration[k].gyro_g_sensitivity, fitted.sensors[k].gyro_g_sensitivity) << "sensor " << k + 1;
    EXPECT_EQ(oracle.sensor_calibration[k].gyro_scale_misalignment, truth.sensor_calibration[k].gyro_scale_misalignment);
    EXPECT_EQ(oracle.sensor_calibration[k].accel_scale_misalignment, truth.sensor_calibration[k].accel_scale_misalignment);
  }
  bench::take_fitted_terms({"gyro_scale_misalignment", "accel_scale_misalignment"}, fitted, oracle);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(oracle.sensor_calibration[k].gyro_scale_misalignment, fitted.sensors[k].gyro_scale_misalignment);
    EXPECT_EQ(oracle.sensor_calibration[k].accel_scale_misalignment, fitted.sensors[k].accel_scale_misalignment);
  }
}

TEST(BenchOracleFitted, EveryListedTermIsKnownAndNothingElse) {
  for (const bench::FittedTerm& t : bench::oracle_fitted_terms()) {
    EXPECT_TRUE(bench::known_oracle_fitted_term(t.key)) << t.key;
    if (t.key == "landings") {  // not a calibration term: it changes what the oracle is fed (below)
      EXPECT_TRUE(bench::oracle_estimates_landings({std::string(t.key)}));
      continue;
    }
    EXPECT_FALSE(bench::oracle_estimates_landings({std::string(t.key)})) << t.key;
    const est::Calibration fitted = fitted_calibration();
    est::EstimatorConfig oracle;
    const est::EstimatorConfig before = oracle;
    bench::take_fitted_terms({std::string(t.key)}, fitted, oracle);
    bool changed = false;
    for (std::size_t k = 0; k < 2; ++k) {
      changed |= oracle.sensor_calibration[k].gyro_g_sensitivity != before.sensor_calibration[k].gyro_g_sensitivity;
      changed |= oracle.sensor_calibration[k].gyro_scale_misalignment != before.sensor_calibration[k].gyro_scale_misalignment;
      changed |= oracle.sensor_calibration[k].accel_scale_misalignment != before.sensor_calibration[k].accel_scale_misalignment;
    }
    EXPECT_TRUE(changed) << t.key << " is listed but takes nothing from the fit";
  }
  EXPECT_FALSE(bench::known_oracle_fitted_term("gyro_bias"));
  EXPECT_FALSE(bench::known_oracle_fitted_term(""));
}

// The landing states at the true spread: a uniform ±0.2° per move is σ 0.115°, in use once both
// servos' end points are calibrated (the oracle's are the true ones).
TEST(BenchOracleFitted, LandingEstimatesTakeTheTrueSpread) {
  est::EstimatorConfig oracle;
  oracle.geometry.landing_sigma_rad = 0.0;  // as oracle_config leaves it
  for (auto& ends : oracle.geometry.endpoints) ends = est::EndpointCalibration{};
  EXPECT_EQ(est::landing_sigma_in_use(oracle)[0], 0.0);
  const double r = 0.2 * 3.14159265358979323846 / 180.0;
  bench::take_landing_estimates({r, 2.0 * r}, oracle);
  const std::array<double, 2> in_use = est::landing_sigma_in_use(oracle);
  EXPECT_NEAR(in_use[0], r / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(in_use[1], 2.0 * r / std::sqrt(3.0), 1e-15);
}

}  // namespace
}  // namespace driftless::test
