#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "driftless/hal/i2c_bus.hpp"
#include "driftless/sim_hal/earth.hpp"
#include "driftless/sim_hal/mpu6050_registers.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "driftless/sim_hal/sim_unit.hpp"
#include "imu_setup.hpp"

namespace driftless::sim {
namespace {

using namespace mpu6050;
constexpr hal::TimeNs kMs = 1'000'000;
constexpr double kDeg = std::numbers::pi / 180.0;

using testing::configure_imu;

std::array<std::uint8_t, 14> burst(hal::I2cBus& bus, std::uint8_t address) {
  std::array<std::uint8_t, 14> raw{};
  EXPECT_EQ(hal::read_registers(bus, address, reg::ACCEL_XOUT_H, raw), hal::I2cStatus::ok);
  return raw;
}

TEST(SimChipsCalibrationRig, FirstOrientationShowsGravityUpAndTheTableRate) {
  auto scenario = make_scenario("calibration-rig", UnitPreset::datasheet);
  ASSERT_TRUE(scenario.has_value());
  const RotaryTableProcedure procedure = std::get<RotaryTableMotion>(scenario->unit.world.motion).procedure;
  const auto timeline = procedure_timeline(procedure);
  const double first_swing_end = timeline[2].end_s;  // lead-in, rest, swing of "+z up"
  ASSERT_EQ(timeline[2].kind, ProcedureSegmentKind::swing);
  std::vector<TruthSample> truth;
  SimUnit unit(scenario->unit, 31);
  unit.set_truth_sink([&truth](const TruthSample& s) { truth.push_back(s); });
  configure_imu(unit.i2c(), 0x68);
  configure_imu(unit.i2c(), 0x69);
  unit.clock().sleep_until(hal::from_seconds(first_swing_end + 1.0));
  ASSERT_GT(truth.size(), static_cast<std::size_t>(200.0 * first_swing_end));

  const double latitude = scenario->unit.world.latitude_rad;
  const double g = earth::normal_gravity_mps2(latitude);
  const auto windows = constant_rate_windows(procedure);
  const Eigen::Vector3d sensor_1_position = scenario->unit.world.mounts[0].pivot_b + scenario->unit.world.mounts[0].lever_arm_b;
  int at_rest = 0;
  int at_table_rate = 0;
  for (const TruthSample& s : truth) {
    if (s.t_s > first_swing_end) break;  // then it turns towards "-z up"
    // Everywhere in the first orientation: +g along z_B, the table centre does not move.
    EXPECT_LT((s.specific_force_b_mps2 - Eigen::Vector3d(0.0, 0.0, g)).norm(), 1e-9) << s.t_s;
    const Eigen::Vector3d earth_b = s.q_nb.conjugate() * earth::earth_rate_n(latitude);
    const Eigen::Vector3d table_rate_b = s.omega_b_radps - earth_b;
    if (s.t_s > 1.0 && s.t_s < timeline[1].end_s) {
      EXPECT_LT(table_rate_b.norm(), 1e-12);
      ++at_rest;
    }
    for (std::size_t w = 0; w < 5; ++w) {
      if (s.t_s <= windows[w].start_s || s.t_s >= windows[w].end_s) continue;
      const double expected = (w % 2 == 0 ? 30.0 : -30.0) * kDeg;
      EXPECT_LT((table_rate_b - Eigen::Vector3d(0.0, 0.0, expected)).norm(), 1e-9) << s.t_s;
      // Sensor 1 sits off the axis (θ = 0, undriven): it feels the centripetal −ω²r, and the
      // tiny tangential term of the Earth's rate turning in B (α = −ω_table × Ω_earth).
      const Eigen::Vector3d centripetal = s.omega_b_radps.cross(s.omega_b_radps.cross(sensor_1_position));
      const Eigen::Vector3d tangential = (-table_rate_b.cross(earth_b)).cross(sensor_1_position);
      EXPECT_LT((s.specific_force_s_mps2[0] - s.specific_force_b_mps2 - centripetal - tangential).norm(), 1e-9);
      EXPECT_NEAR(centripetal.x(), -expected * expected * sensor_1_position.x(), 1e-5);
      ++at_table_rate;
    }
  }
  EXPECT_GT(at_rest, 50 * 190);
  EXPECT_GT(at_table_rate, 23 * 190);
}

TEST(SimChipsCalibrationRig, UnitSeedKeepsTheUnitAndItsChipClocksAcrossRuns) {
  SimUnitConfig config;
  config.unit_seed = 4242;
  SimUnit calibration_run(config, 1);
  SimUnit lab_run(config, 2);
  config.unit_seed = 4243;
  SimUnit other_unit(config, 1);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(calibration_run.imu(i).config().clock_frequency_error, lab_run.imu(i).config().clock_frequency_error);
    EXPECT_NE(calibration_run.imu(i).config().clock_frequency_error, other_unit.imu(i).config().clock_frequency_error);
  }
  const UnitCalibrationTruth a = calibration_run.calibration_truth();
  const UnitCalibrationTruth b = lab_run.calibration_truth();
  const UnitCalibrationTruth c = other_unit.calibration_truth();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.sensor[i].accel_scale_misalignment, b.sensor[i].accel_scale_misalignment);
    EXPECT_EQ(a.sensor[i].gyro_scale_misalignment, b.sensor[i].gyro_scale_misalignment);
    EXPECT_EQ(a.sensor[i].g_sensitivity, b.sensor[i].g_sensitivity);
    EXPECT_EQ(a.sensor[i].settled_angle_rad, b.sensor[i].settled_angle_rad);
    EXPECT_NE(a.sensor[i].accel_scale_misalignment, c.sensor[i].accel_scale_misalignment);
    EXPECT_NE(a.sensor[i].settled_angle_rad, c.sensor[i].settled_angle_rad);
  }
  // Same unit, different noise: the bytes the chips put out differ.
  for (SimUnit* unit : {&calibration_run, &lab_run}) {
    configure_imu(unit->i2c(), 0x68);
    unit->clock().sleep_until(unit->clock().now() + 200 * kMs);
  }
  EXPECT_NE(burst(calibration_run.i2c(), 0x68), burst(lab_run.i2c(), 0x68));
}

TEST(SimChipsCalibrationRig, NoUnitSeedKeepsTheSingleSeedUnit) {
  SimUnitConfig config;
  SimUnit single(config, 9);
  config.unit_seed = 9;
  SimUnit split(config, 9);
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(single.imu(i).config().clock_frequency_error, split.imu(i).config().clock_frequency_error);
  for (SimUnit* unit : {&single, &split}) {
    configure_imu(unit->i2c(), 0x68);
    configure_imu(unit->i2c(), 0x69);
    unit->clock().sleep_until(unit->clock().now() + 300 * kMs);
  }
  EXPECT_EQ(burst(single.i2c(), 0x68), burst(split.i2c(), 0x68));
  EXPECT_EQ(burst(single.i2c(), 0x69), burst(split.i2c(), 0x69));
}

}  // namespace
}  // namespace driftless::sim
