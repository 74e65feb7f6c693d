// The truth a calibrated unit's bias estimates are compared with (truth.csv's *_filter columns, the
// bench's bias error): the biases the filters converge to are that, within their σ, and not the raw
// sensor bias, which holds the g-sensitivity and the scale error the calibration takes out.
#include <gtest/gtest.h>

#include <optional>

#include "driftless/sim_board/filter_bias_truth.hpp"
#include "sim_run.hpp"

namespace driftless::test {
namespace {

TEST(FirmwareFilterBiasTruth, ACalibratedUnitsFiltersConvergeToItAndNotToTheRawBias) {
  const sim::SimUnitConfig scenario = SimRun::scenario("lab", sim::UnitPreset::datasheet);
  constexpr std::uint64_t kSeed = 7;
  fw::UnitConfig config;
  const sim::UnitCalibrationTruth unit_truth = SimRun(scenario, config, kSeed).unit.calibration_truth();
  // The unit calibrated perfectly: the firmware de-rotates at the commanded angles, which the true
  // end points are measured at.
  simboard::EndAngles commanded{}, settled{};
  for (std::size_t k = 0; k < 2; ++k) {
    commanded[k] = unit_truth.sensor[k].commanded_angle_rad;
    settled[k] = unit_truth.sensor[k].settled_angle_rad;
  }
  est::apply_calibration(simboard::truth_calibration(unit_truth, commanded, settled), config.estimator);
  SimRun run(scenario, config, kSeed);
  ASSERT_EQ(run.unit.calibration_truth().sensor[0].g_sensitivity, unit_truth.sensor[0].g_sensitivity);  // the same unit
  const simboard::FilterBiasTruth filter_truth(run.config.estimator, unit_truth);
  std::optional<sim::TruthSample> last_at_rest;
  std::size_t moving_with_truth = 0;
  run.board.add_truth_sink([&](const sim::TruthSample& t) {
    const bool moving = std::abs(t.theta_rate_radps[0]) > 1e-6 || std::abs(t.theta_rate_radps[1]) > 1e-6;  // 0.2 °/h
    if (filter_truth.at(t)) {
      last_at_rest = t;
      moving_with_truth += moving ? 1 : 0;
    }
  });
  ASSERT_TRUE(run.start()) << run.last_error;
  run.run_for(300.0);
  ASSERT_TRUE(last_at_rest.has_value());
  EXPECT_GT(last_at_rest->t_s, hal::to_seconds(run.unit.clock().now()) - 6.0);  // within the last dwell
  EXPECT_EQ(moving_with_truth, 0u);  // a moving servo's rate is in ω_S: no filter truth then

  const simboard::FilterBias truth = *filter_truth.at(*last_at_rest);
  const est::Estimator<double>& estimator = run.loop->estimator();
  double raw_gyro_worst_sigma = 0.0;
  for (int k = 0; k < 2; ++k) {
    const auto s = static_cast<std::size_t>(k);
    const Eigen::Vector3d gyro_error = estimator.gyro_filter().bias(k) - truth.gyro[s];
    const Eigen::Vector3d accel_error = estimator.accel_filter().bias(k) - truth.accel[s];
    for (int a = 0; a < 3; ++a) {
      EXPECT_LT(std::abs(gyro_error[a]), 4.0 * estimator.gyro_filter().sigma(k)[a]) << "gyro " << k + 1 << " axis " << a;
      EXPECT_LT(std::abs(accel_error[a]), 4.0 * estimator.accel_filter().sigma(k)[a]) << "accel " << k + 1 << " axis " << a;
      const double raw_error = estimator.gyro_filter().bias(k)[a] - last_at_rest->gyro_bias_radps[s][a];
      raw_gyro_worst_sigma = std::max(raw_gyro_worst_sigma, std::abs(raw_error) / estimator.gyro_filter().sigma(k)[a]);
    }
  }
  EXPECT_GT(raw_gyro_worst_sigma, 20.0);  // the raw bias is not what the filter holds
}

}  // namespace
}  // namespace driftless::test
