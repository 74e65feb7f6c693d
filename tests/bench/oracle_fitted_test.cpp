// The --oracle-fitted experiment swaps exactly the terms it names, for both sensors, and nothing else.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace driftless::test
