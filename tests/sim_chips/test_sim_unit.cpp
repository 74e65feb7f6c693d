#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "driftless/hal/i2c_bus.hpp"
#include "driftless/sim_hal/mpu6050_registers.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "driftless/sim_hal/sim_unit.hpp"
#include "imu_setup.hpp"

namespace driftless::sim {
namespace {

using namespace mpu6050;
constexpr hal::TimeNs kMs = 1'000'000;

using testing::configure_imu;

std::array<std::int16_t, 7> burst(hal::I2cBus& bus, std::uint8_t address) {
  std::array<std::uint8_t, 14> raw{};
  EXPECT_EQ(hal::read_registers(bus, address, reg::ACCEL_XOUT_H, raw), hal::I2cStatus::ok);
  std::array<std::int16_t, 7> v{};
  for (std::size_t i = 0; i < 7; ++i) {
    v[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1]));
  }
  return v;
}

// Runs a driver-like loop for `samples` data-ready edges of sensor 1, reading both sensors.
void run(SimUnit& unit, int samples) {
  configure_imu(unit.i2c(), 0x68);
  configure_imu(unit.i2c(), 0x69);
  hal::EdgeEvent event{};
  for (int i = 0; i < samples; ++i) {
    ASSERT_EQ(unit.data_ready(0).wait_edge(50 * kMs, event), hal::EdgeWait::edge);
    (void)burst(unit.i2c(), 0x68);
    (void)burst(unit.i2c(), 0x69);
  }
}

TEST(SimChipsSimUnit, StationaryUnitReadsGravityOnZ) {
  SimUnit unit(SimUnitConfig{}, 7);
  configure_imu(unit.i2c(), 0x68);
  configure_imu(unit.i2c(), 0x69);
  unit.clock().sleep_until(unit.clock().now() + 200 * kMs);
  for (std::uint8_t address : {std::uint8_t{0x68}, std::uint8_t{0x69}}) {
    const auto v = burst(unit.i2c(), address);
    // Level and at rest, θ = 0: specific force +1 g along z; datasheet offsets stay below 0.1 g.
    EXPECT_NEAR(v[2] / 16384.0, 1.0, 0.1) << std::hex << int{address};
    EXPECT_NEAR(v[0] / 16384.0, 0.0, 0.1);
    EXPECT_NEAR(v[1] / 16384.0, 0.0, 0.1);
    EXPECT_NEAR(v[3] / 340.0 + 36.53, 25.0, 3.0);
    EXPECT_NEAR(v[4] / 131.0, 0.0, 25.0);  // at rest: only the ±20 °/s zero-rate offset
  }
  EXPECT_TRUE(unit.imu(0).errors().empty()) << unit.imu(0).describe_errors();
}

TEST(SimChipsSimUnit, TruthIsRecordedAtEverySensorOneSample) {
  SimUnit unit(SimUnitConfig{}, 7);
  run(unit, 50);
  const auto truth = unit.drain_truth();
  ASSERT_GE(truth.size(), 50U);
  const double period = 1.0 / unit.imu(0).output_rate_hz();
  for (std::size_t i = 1; i < truth.size(); ++i) {
    EXPECT_NEAR(truth[i].t_s - truth[i - 1].t_s, period, 2e-9);
  }
  EXPECT_NEAR(truth.back().specific_force_b_mps2.z(), 9.81, 0.02);
}

// The ideal chain must be the chip's own signal chain on the true input: with sensor errors off
// the two agree to the quantization, in flight (turns, airframe vibration at 20–200 Hz, servo
// moves), at each chip's own sample instants, through a signal-path reset.
TEST(SimChipsSimUnit, ChipSamplesCarryWhatThePerfectChipWouldHaveReadAtItsOwnInstant) {
  std::optional<Scenario> flight = make_scenario("flight", UnitPreset::datasheet);
  ASSERT_TRUE(flight.has_value());
  SimUnitConfig config = flight->unit;
  config.world.effects.sensor_errors = false;
  SimUnit unit(config, 7);
  std::array<std::vector<ChipSampleTruth>, 2> chip;
  std::array<std::vector<hal::TimeNs>, 2> instants;
  unit.set_chip_sample_sink([&](const ChipSampleTruth& c) { chip[static_cast<std::size_t>(c.sensor)].push_back(c); });
  configure_imu(unit.i2c(), 0x68);
  configure_imu(unit.i2c(), 0x69);
  constexpr double kGyroLsbRadps = 1.0 / 131.0 * 0.017453292519943295;
  constexpr double kAccelLsbMps2 = 9.80665 / 16384.0;
  hal::EdgeEvent event{};
  std::array<std::size_t, 2> compared{};
  std::array<double, 2> largest_change{};
  for (int i = 0; i < 400; ++i) {
    if (i == 200) {  // both signal paths restart; the ideal chain must restart with them
      ASSERT_EQ(hal::write_register(unit.i2c(), 0x69, reg::SIGNAL_PATH_RESET, bit::GYRO_RESET | bit::ACCEL_RESET),
                hal::I2cStatus::ok);
    }
    ASSERT_EQ(unit.data_ready(0).wait_edge(50 * kMs, event), hal::EdgeWait::edge);
    for (std::size_t k = 0; k < 2; ++k) {
      const auto v = burst(unit.i2c(), k == 0 ? 0x68 : 0x69);
      if (chip[k].empty() || chip[k].back().t_s < 0.1) continue;  // past the chips' start-up
      const ChipSampleTruth& c = chip[k].back();
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(v[static_cast<std::size_t>(a)] * kAccelLsbMps2, c.accel_mps2[a], 0.51 * kAccelLsbMps2) << k << " " << i;
        EXPECT_NEAR(v[static_cast<std::size_t>(4 + a)] * kGyroLsbRadps, c.gyro_radps[a], 0.51 * kGyroLsbRadps) << k << " " << i;
      }
      if (chip[k].size() >= 2) {
        largest_change[k] = std::max(largest_change[k], (c.gyro_radps - chip[k][chip[k].size() - 2].gyro_radps).norm());
      }
      ++compared[k];
    }
  }
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_GT(compared[k], 300U);
    EXPECT_GT(largest_change[k], 20 * kGyroLsbRadps) << "the test needs a signal that moves";
  }
  // Each chip's samples at its own instants: the two chips' clocks differ.
  ASSERT_GE(chip[0].size(), 100U);
  ASSERT_GE(chip[1].size(), 100U);
  EXPECT_NE(chip[0][50].t_s, chip[1][50].t_s);
  const double period = 1.0 / unit.imu(1).output_rate_hz();
  EXPECT_NEAR(chip[1][51].t_s - chip[1][50].t_s, period, 2e-9);
}

TEST(SimChipsSimUnit, ChipClocksDifferUnlessMadeIdentical) {
  SimUnit unit(SimUnitConfig{}, 7);
  const double e0 = unit.imu(0).config().clock_frequency_error;
  const double e1 = unit.imu(1).config().clock_frequency_error;
  EXPECT_NE(e0, e1);
  EXPECT_LE(std::abs(e0), 1e-3);
  EXPECT_LE(std::abs(e1), 1e-3);
  SimUnitConfig same;
  same.identical_chip_clocks = true;
  SimUnit lockstep(same, 7);
  EXPECT_EQ(lockstep.imu(0).config().clock_frequency_error, lockstep.imu(1).config().clock_frequency_error);
}

// The bench's same_sample_instants experiment: with one sample clock both chips' data-ready edges
// fall on the same instants; without it they drift apart by up to a sample period.
TEST(SimChipsSimUnit, ACommonSampleClockMakesBothChipsSampleAtTheSameInstants) {
  for (const bool common : {false, true}) {
    SimUnitConfig config;
    config.common_sample_clock = common;
    SimUnit unit(config, 7);
    configure_imu(unit.i2c(), 0x68);
    configure_imu(unit.i2c(), 0x69);
    hal::EdgeEvent first{}, second{};
    double largest_offset_ns = 0.0;
    for (int i = 0; i < 400; ++i) {
      ASSERT_EQ(unit.data_ready(0).wait_edge(50 * kMs, first), hal::EdgeWait::edge);
      ASSERT_EQ(unit.data_ready(1).wait_edge(50 * kMs, second), hal::EdgeWait::edge);
      if (i < 20) continue;  // past the two bring-ups
      largest_offset_ns = std::max(largest_offset_ns, std::abs(static_cast<double>(second.timestamp - first.timestamp)));
      (void)burst(unit.i2c(), 0x68);
      (void)burst(unit.i2c(), 0x69);
    }
    if (common) {
      EXPECT_EQ(unit.imu(0).config().clock_frequency_error, unit.imu(1).config().clock_frequency_error);
      EXPECT_LE(largest_offset_ns, 1.0) << "edges apart by " << largest_offset_ns << " ns";
    } else {
      EXPECT_GT(largest_offset_ns, 10'000.0) << "independent clocks should drift apart";
    }
  }
}

TEST(SimChipsSimUnit, SameSeedSameBytesDifferentSeedDifferentBytes) {
  SimUnit a(SimUnitConfig{}, 42), b(SimUnitConfig{}, 42), c(SimUnitConfig{}, 43);
  std::vector<std::uint8_t> bytes_a, bytes_b;
  a.bus().set_tap([&](std::uint8_t, auto, std::span<const std::uint8_t> rx, hal::I2cStatus) {
    bytes_a.insert(bytes_a.end(), rx.begin(), rx.end());
  });
  b.bus().set_tap([&](std::uint8_t, auto, std::span<const std::uint8_t> rx, hal::I2cStatus) {
    bytes_b.insert(bytes_b.end(), rx.begin(), rx.end());
  });
  run(a, 200);
  run(b, 200);
  run(c, 200);
  ASSERT_FALSE(bytes_a.empty());
  EXPECT_EQ(bytes_a, bytes_b);
  EXPECT_EQ(a.bus().traffic_hash(), b.bus().traffic_hash());
  EXPECT_NE(a.bus().traffic_hash(), c.bus().traffic_hash());
}

TEST(SimChipsSimUnit, ScriptedFaultsHitTheirTargetsAtTheirTimes) {
  SimUnitConfig config;
  Fault nack;
  nack.at = 300 * kMs;
  nack.kind = FaultKind::i2c_nack;
  nack.target = 1;
  nack.count = 2;
  Fault reset;
  reset.at = 400 * kMs;
  reset.kind = FaultKind::sensor_reset;
  reset.target = 0;
  config.faults = {reset, nack};
  SimUnit unit(config, 3);
  configure_imu(unit.i2c(), 0x68);
  configure_imu(unit.i2c(), 0x69);
  unit.clock().sleep_until(310 * kMs);
  std::uint8_t who = 0;
  EXPECT_EQ(hal::read_register(unit.i2c(), 0x69, reg::WHO_AM_I, who), hal::I2cStatus::nack_address);
  EXPECT_EQ(hal::read_register(unit.i2c(), 0x68, reg::WHO_AM_I, who), hal::I2cStatus::ok);
  EXPECT_EQ(hal::read_register(unit.i2c(), 0x69, reg::WHO_AM_I, who), hal::I2cStatus::nack_address);
  EXPECT_EQ(hal::read_register(unit.i2c(), 0x69, reg::WHO_AM_I, who), hal::I2cStatus::ok);
  EXPECT_EQ(who, 0x68);
  EXPECT_TRUE(unit.imu(0).sampling());
  unit.clock().sleep_until(410 * kMs);
  EXPECT_FALSE(unit.imu(0).sampling());  // brown-out: back asleep with defaults
  std::uint8_t pwr = 0;
  EXPECT_EQ(hal::read_register(unit.i2c(), 0x68, reg::PWR_MGMT_1, pwr), hal::I2cStatus::ok);
  EXPECT_EQ(pwr, 0x40);
  EXPECT_EQ(unit.faults_applied(), 2U);
}

TEST(SimChipsSimUnit, PwmChannelsDriveTheServos) {
  SimUnit unit(SimUnitConfig{}, 5);
  hal::I2cBus& bus = unit.i2c();
  namespace p = pca9685;
  ASSERT_EQ(hal::write_register(bus, 0x40, p::PRE_SCALE, 121), hal::I2cStatus::ok);  // 50 Hz
  ASSERT_EQ(hal::write_register(bus, 0x40, p::MODE1, p::AI | p::ALLCALL), hal::I2cStatus::ok);
  unit.clock().sleep_until(unit.clock().now() + 1 * kMs);
  // 2.0 ms pulse on channel 0 (servo 1): count = 2e-3 · 50.03 · 4096 ≈ 410.
  const std::array<std::uint8_t, 5> tx{p::led_on_l(0), 0, 0, 410 & 0xFF, 410 >> 8};
  ASSERT_EQ(bus.write(0x40, tx), hal::I2cStatus::ok);
  EXPECT_NEAR(unit.pwm().pulse_width_s(0), 2.0e-3, 0.01e-3);
  configure_imu(bus, 0x68);
  unit.clock().sleep_until(unit.clock().now() + 1500 * kMs);
  (void)burst(bus, 0x68);  // a sample advances the world and records truth
  const auto truth = unit.drain_truth();
  ASSERT_FALSE(truth.empty());
  // 2.0 ms = +90°; the servo has had 1.5 s to get there (settling offsets are a few degrees).
  EXPECT_NEAR(truth.back().theta_rad[0], 1.5708, 0.1);
  EXPECT_NEAR(truth.back().theta_rad[1], 0.0, 0.05);
}

}  // namespace
}  // namespace driftless::sim

namespace driftless::sim {
namespace {

TEST(SimChipsSimUnit, BadFaultsAndIndicesAreRejectedClearly) {
  SimUnitConfig config;
  Fault bad;
  bad.target = 3;  // 0, 1, or both (kBothTargets = 2)
  config.faults = {bad};
  EXPECT_THROW(SimUnit(config, 1), std::invalid_argument);
  SimUnit unit(SimUnitConfig{}, 1);
  EXPECT_THROW(unit.data_ready(2), std::out_of_range);
  unit.clock().sleep_until(10'000'000);
  Fault late;
  late.at = 5'000'000;
  EXPECT_THROW(unit.schedule_fault(late), std::invalid_argument);
  Fault negative;
  negative.at = 20'000'000;
  negative.duration = -1;
  negative.kind = FaultKind::stuck_data;
  EXPECT_THROW(unit.schedule_fault(negative), std::invalid_argument);
}

}  // namespace
}  // namespace driftless::sim
