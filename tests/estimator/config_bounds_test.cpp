// Every configuration the validation accepts keeps the filter finite, in double and in float (the
// microcontroller's type), and a damaged time stamp cannot ruin it for the rest of the run.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "driftless/estimator/estimator.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

using test::SyntheticUnit;

// Every filter parameter at the same end of what validate() accepts.
EstimatorConfig at_bounds(bool largest) {
  EstimatorConfig c = test::test_config(1000.0);  // the fastest rate the chip makes: the largest R
  const auto set = [largest](BiasFilterConfig& f, double full_scale) {
    const double v = largest ? full_scale : 0.0;
    f.noise_density = {largest ? full_scale : 1e-10, largest ? full_scale : 1e-10};
    f.bias_random_walk = {v, v};
    f.initial_sigma = largest ? full_scale : 1e-12;
    f.recovery_sigma = v;
    f.temperature_coefficient_sigma = v;
    f.temperature_coefficient_walk = v;
    f.bias_correlation_time_s = largest ? 1e9 : 0.0;
    f.gate_chi2 = largest ? 1e300 : 1e-300;
    f.max_consecutive_rejections = 1;
  };
  set(c.gyro, 2000.0 * std::acos(-1.0) / 180.0);
  set(c.accel, 16.0 * 9.80665);
  // The step detector at its most eager: it alarms and widens as often as it can.
  c.step_detector.time_constant_s = largest ? 0.05 : 3600.0;
  c.step_detector.threshold = largest ? 1.0 : 1e6;
  c.step_detector.widen_factor = largest ? 100.0 : 0.0;
  c.step_detector.run_uncalibrated = true;
  return c;
}

template <typename Scalar>
void expect_finite(const Estimator<Scalar>& e, const char* what) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(e.gyro_filter().bias(i).allFinite()) << what;
    EXPECT_TRUE(e.gyro_filter().sigma(i).allFinite()) << what;
    EXPECT_TRUE(e.accel_filter().bias(i).allFinite()) << what;
    EXPECT_TRUE(e.accel_filter().sigma(i).allFinite()) << what;
  }
}

template <typename Scalar>
void run_at_bounds(bool largest) {
  SyntheticUnit unit;
  unit.config = at_bounds(largest);
  ASSERT_TRUE(validate(unit.config).empty()) << validate(unit.config).front().field << ": " << validate(unit.config).front().message;
  Estimator<Scalar> estimator(unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  for (int k = 0; k < 20'000; ++k) {
    const auto& out = estimator.step(est::cast_sample<Scalar>(unit.sample(k * dt, dt)));
    ASSERT_TRUE(out.gyro_radps.allFinite() && out.accel_mps2.allFinite()) << "sample " << k;
  }
  expect_finite(estimator, largest ? "largest" : "smallest");
}

TEST(EstimatorConfigBounds, LargestAcceptedValuesKeepTheFilterFinite) {
  run_at_bounds<double>(true);
  run_at_bounds<float>(true);
}

TEST(EstimatorConfigBounds, SmallestAcceptedValuesKeepTheFilterFinite) {
  run_at_bounds<double>(false);
  run_at_bounds<float>(false);
}

TEST(EstimatorConfigBounds, JustBeyondTheBoundsIsRefused) {
  EstimatorConfig c = at_bounds(true);
  c.gyro.noise_density[0] *= 1.01;
  c.accel.initial_sigma *= 1.01;
  c.gyro.bias_correlation_time_s = 1.01e9;
  EXPECT_EQ(validate(c).size(), 3u);
  c = at_bounds(false);
  c.accel.noise_density[1] = 0.99e-10;
  EXPECT_EQ(validate(c).size(), 1u);
}

// One sample stamped 1e300 s, one stamped NaN: each is flagged, and the filter goes on as if the
// samples had been stamped right (a jump no run lives through adds no process noise).
TEST(EstimatorConfigBounds, ADamagedTimeStampIsFlaggedAndLeavesTheFilterIntact) {
  for (const double damaged_t : {1e300, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    SyntheticUnit clean_unit;
    clean_unit.config = test::test_config();
    SyntheticUnit damaged_unit = clean_unit;
    Estimator<double> clean(clean_unit.config);
    Estimator<double> damaged(damaged_unit.config);
    const double dt = 1.0 / clean_unit.config.sample_rate_hz;
    int anomalies = 0;
    for (int k = 0; k < 6000; ++k) {
      clean.step(clean_unit.sample(k * dt, dt));
      DualImuSample s = damaged_unit.sample(k * dt, dt);
      if (k == 3000) s.t_s = damaged_t;
      if ((damaged.step(s).flags & output_flags::timing_anomaly) != 0) ++anomalies;
    }
    EXPECT_EQ(anomalies, 2) << damaged_t;  // the damaged sample and the one after it
    expect_finite(damaged, "damaged");
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT((damaged.gyro_filter().bias(i) - clean.gyro_filter().bias(i)).norm(), 0.1 * clean.gyro_filter().sigma(i).norm())
          << damaged_t;
      EXPECT_LT((damaged.accel_filter().sigma(i) - clean.accel_filter().sigma(i)).norm(), 0.1 * clean.accel_filter().sigma(i).norm())
          << damaged_t;
    }
  }
}

}  // namespace
}  // namespace driftless::est
