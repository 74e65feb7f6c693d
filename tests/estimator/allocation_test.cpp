// Proves that an estimator step never touches the heap: the global allocation functions are
// replaced with counting ones for this binary only.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/counting_allocator.hpp"
#include "driftless/estimator/calibration.hpp"
#include "driftless/estimator/estimator.hpp"
#include "synthetic_unit.hpp"

namespace driftless::est {
namespace {

// `temperature_coefficient_sigma` or `landing_sigma_rad` < 0 keeps the configuration's default.
template <typename Scalar>
void expect_no_allocation_per_step(double temperature_coefficient_sigma = -1.0, double landing_sigma_rad = -1.0) {
  test::SyntheticUnit unit;
  unit.config = test::test_config();
  unit.landing_spread_rad = 0.003;
  if (landing_sigma_rad >= 0.0) unit.config.geometry.landing_sigma_rad = landing_sigma_rad;
  if (temperature_coefficient_sigma >= 0.0) {
    unit.config.gyro.temperature_coefficient_sigma = temperature_coefficient_sigma;
    unit.config.accel.temperature_coefficient_sigma = temperature_coefficient_sigma;
    unit.temp_rate_cps = {0.02, 0.01};
  }
  // With a calibration loaded: the corrections and end-point rotations are on the step's path too.
  Calibration calibration;
  for (std::size_t i = 0; i < 2; ++i) {
    calibration.sensors[i].gyro_g_sensitivity(0, 2) = 1.7e-4;
    calibration.sensors[i].accel_scale_misalignment(1, 1) = 1.01;
    EndpointCalibration ends;
    for (std::size_t e = 0; e < 2; ++e)
      ends.sensor_to_body[e] = sensor_to_body<double>(unit.config.geometry, static_cast<int>(i), ends.angle_rad[e] + 0.01);
    calibration.endpoints[i] = ends;
  }
  apply_calibration(calibration, unit.config);
  const double dt = 1.0 / unit.config.sample_rate_hz;
  std::vector<DualImuSampleT<Scalar>> samples;
  for (long k = 0; k < 20000; ++k) {
    samples.push_back(est::cast_sample<Scalar>(unit.sample(static_cast<double>(k) * dt, dt)));
  }
  Estimator<Scalar> estimator(unit.config);
  const long before = test::allocation_count();
  Scalar checksum = 0;
  for (const auto& s : samples) checksum += estimator.step(s).gyro_radps.x();
  estimator.reset();
  const long after = test::allocation_count();
  EXPECT_EQ(after - before, 0) << "allocations in " << samples.size() << " steps";
  EXPECT_TRUE(std::isfinite(static_cast<double>(checksum)));
  EXPECT_GT(estimator.gyro_filter().accepted_updates() + estimator.gyro_filter().rejected_updates(), 0u);
}

TEST(EstimatorAllocation, CountingWorks) {
  const long before = test::allocation_count();
  // A direct call: a new-expression paired with delete may legally be elided by the compiler.
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(test::allocation_count() - before, 1);
}

TEST(EstimatorAllocation, DoubleStepAllocatesNothing) { expect_no_allocation_per_step<double>(); }
TEST(EstimatorAllocation, FloatStepAllocatesNothing) { expect_no_allocation_per_step<float>(); }
TEST(EstimatorAllocation, TemperatureStatesAllocateNothing) {
  expect_no_allocation_per_step<double>(1e-3);
  expect_no_allocation_per_step<float>(1e-3);
}
TEST(EstimatorAllocation, WithoutTemperatureStatesAllocatesNothing) {
  expect_no_allocation_per_step<double>(0.0);
  expect_no_allocation_per_step<float>(0.0);
}
TEST(EstimatorAllocation, EveryFilterLayoutAllocatesNothing) {
  for (const double temperature_sigma : {0.0, 1e-3}) {
    for (const double landing_sigma : {0.0, 0.002}) {
      expect_no_allocation_per_step<double>(temperature_sigma, landing_sigma);
      expect_no_allocation_per_step<float>(temperature_sigma, landing_sigma);
    }
  }
}

}  // namespace
}  // namespace driftless::est
