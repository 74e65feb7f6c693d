// The field faults the simulated unit injects at the chip level: each one does to the bus, the
// registers or the data-ready line what the real fault does, at its time and for its duration.
#include <gtest/gtest.h>

#include <array>

#include "driftless/hal/i2c_bus.hpp"
#include "driftless/sim_hal/mpu6050_registers.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "driftless/sim_hal/sim_unit.hpp"
#include "imu_setup.hpp"

namespace driftless::sim {
namespace {

using namespace mpu6050;
using testing::configure_imu;
constexpr hal::TimeNs kMs = 1'000'000;

SimUnitConfig with_fault(const Fault& fault) {
  SimUnitConfig config;
  config.faults = {fault};
  return config;
}

hal::I2cStatus who_am_i(SimUnit& unit, std::uint8_t address, std::uint8_t& who) {
  return hal::read_register(unit.i2c(), address, reg::WHO_AM_I, who);
}

// Data-ready edges of `sensor` until `end` (the line's queue drained as it fills).
int edges_until(SimUnit& unit, int sensor, hal::TimeNs end) {
  int edges = 0;
  hal::EdgeEvent event{};
  while (unit.clock().now() < end) {
    if (unit.data_ready(sensor).wait_edge(end - unit.clock().now(), event) == hal::EdgeWait::edge) ++edges;
  }
  return edges;
}

TEST(SimChipsFieldFaults, ABusHeldLowFailsEveryTransactionToEveryChipUntilItIsReleased) {
  SimUnit unit(with_fault(typical_fault(FaultKind::bus_low, 100 * kMs, 0)), 3);
  unit.clock().sleep_until(150 * kMs);
  std::uint8_t who = 0;
  for (std::uint8_t address : {std::uint8_t{0x68}, std::uint8_t{0x69}, std::uint8_t{0x40}})
    EXPECT_EQ(who_am_i(unit, address, who), hal::I2cStatus::bus_error) << int{address};
  EXPECT_EQ(unit.bus().stats(0x69).bus_errors, 1U);
  unit.clock().sleep_until(601 * kMs);  // the typical hold is 0.5 s
  EXPECT_EQ(who_am_i(unit, 0x68, who), hal::I2cStatus::ok);
  EXPECT_EQ(who, 0x68);
}

TEST(SimChipsFieldFaults, AnotherChipAnswersWhoAmIForTheFaultsDuration) {
  Fault f = typical_fault(FaultKind::wrong_whoami, 100 * kMs, 1);
  f.duration = 200 * kMs;
  SimUnit unit(with_fault(f), 3);
  std::uint8_t who = 0;
  unit.clock().sleep_until(150 * kMs);
  ASSERT_EQ(who_am_i(unit, 0x69, who), hal::I2cStatus::ok);
  EXPECT_EQ(who, 0x70);
  ASSERT_EQ(who_am_i(unit, 0x68, who), hal::I2cStatus::ok);
  EXPECT_EQ(who, 0x68);  // only its target
  unit.clock().sleep_until(301 * kMs);
  ASSERT_EQ(who_am_i(unit, 0x69, who), hal::I2cStatus::ok);
  EXPECT_EQ(who, 0x68);
}

TEST(SimChipsFieldFaults, ACorruptedRangeRegisterChangesWhatTheChipOutputs) {
  SimUnit unit(with_fault(typical_fault(FaultKind::register_corrupt, 500 * kMs, 0)), 3);
  configure_imu(unit.i2c(), 0x68);
  unit.clock().sleep_until(400 * kMs);
  std::uint8_t gyro_config = 0xFF;
  ASSERT_EQ(hal::read_register(unit.i2c(), 0x68, reg::GYRO_CONFIG, gyro_config), hal::I2cStatus::ok);
  EXPECT_EQ(gyro_config, 0x00);
  unit.clock().sleep_until(600 * kMs);
  ASSERT_EQ(hal::read_register(unit.i2c(), 0x68, reg::GYRO_CONFIG, gyro_config), hal::I2cStatus::ok);
  EXPECT_EQ(gyro_config, 0x18);  // FS_SEL 3: ±2000 °/s, 1/8 of the counts per °/s
}

TEST(SimChipsFieldFaults, APca9685WithoutPowerCutsThePulsesAndComesBackAtItsDefaults) {
  SimUnit unit(with_fault(typical_fault(FaultKind::pwm_gone, 200 * kMs, 0)), 5);
  hal::I2cBus& bus = unit.i2c();
  namespace p = pca9685;
  ASSERT_EQ(hal::write_register(bus, 0x40, p::PRE_SCALE, 121), hal::I2cStatus::ok);
  ASSERT_EQ(hal::write_register(bus, 0x40, p::MODE1, p::AI), hal::I2cStatus::ok);
  unit.clock().sleep_until(unit.clock().now() + 1 * kMs);
  const std::array<std::uint8_t, 5> tx{p::led_on_l(0), 0, 0, 410 & 0xFF, 410 >> 8};
  ASSERT_EQ(bus.write(0x40, tx), hal::I2cStatus::ok);
  EXPECT_GT(unit.pwm().pulse_width_s(0), 1.9e-3);
  unit.clock().sleep_until(300 * kMs);
  EXPECT_EQ(unit.pwm().pulse_width_s(0), 0.0);  // power gone: no pulse
  std::uint8_t mode1 = 0;
  EXPECT_EQ(hal::read_register(bus, 0x40, p::MODE1, mode1), hal::I2cStatus::nack_address);
  unit.clock().sleep_until(2201 * kMs);  // the typical outage is 2 s
  ASSERT_EQ(hal::read_register(bus, 0x40, p::MODE1, mode1), hal::I2cStatus::ok);
  EXPECT_NE(mode1 & p::SLEEP, 0);  // power-on default: asleep
}

TEST(SimChipsFieldFaults, ADeadDataReadyLineDeliversNoEdgeForItsDuration) {
  SimUnit unit(with_fault(typical_fault(FaultKind::drdy_missing, 500 * kMs, 0)), 3);
  configure_imu(unit.i2c(), 0x68);
  unit.clock().sleep_until(400 * kMs);
  EXPECT_GE(edges_until(unit, 0, 500 * kMs), 19);  // 200 Hz
  EXPECT_EQ(edges_until(unit, 0, 1500 * kMs), 0);  // the typical second without edges
  EXPECT_GE(edges_until(unit, 0, 1600 * kMs), 19);
}

TEST(SimChipsFieldFaults, SpuriousDataReadyEdgesComeAtTheirRateOnlyDuringTheFaultAndAreSeeded) {
  const auto spurious_in_window = [](std::uint64_t seed) {
    Fault f = typical_fault(FaultKind::drdy_spurious, 200 * kMs, 1);  // 500 Hz for 1 s
    SimUnit unit(with_fault(f), seed);
    configure_imu(unit.i2c(), 0x69);
    (void)edges_until(unit, 1, 100 * kMs);  // start-up's edges drained
    const int before = edges_until(unit, 1, 200 * kMs);
    const int during = edges_until(unit, 1, 1200 * kMs);
    const int after = edges_until(unit, 1, 1300 * kMs);
    EXPECT_NEAR(before, 20, 1);
    EXPECT_NEAR(after, 20, 1);
    EXPECT_EQ(edges_until(unit, 0, 1300 * kMs), 0);  // sensor 1 was never configured: its line is quiet
    return std::pair{during - 200, unit.line(1).spurious_edges()};
  };
  const auto [extra, counted] = spurious_in_window(4);
  EXPECT_NEAR(extra, 500, 100);  // Poisson, mean 500: ±4.5σ
  EXPECT_EQ(static_cast<std::uint64_t>(extra), counted);
  EXPECT_EQ(spurious_in_window(4).second, counted);
  EXPECT_NE(spurious_in_window(5).second, counted);
}

TEST(SimChipsFieldFaults, BothAsTargetHitsBothSensors) {
  Fault f = typical_fault(FaultKind::sensor_reset, 300 * kMs, kBothTargets);
  SimUnit unit(with_fault(f), 3);
  configure_imu(unit.i2c(), 0x68);
  configure_imu(unit.i2c(), 0x69);
  unit.clock().sleep_until(250 * kMs);
  EXPECT_TRUE(unit.imu(0).sampling() && unit.imu(1).sampling());
  unit.clock().sleep_until(310 * kMs);
  EXPECT_FALSE(unit.imu(0).sampling());
  EXPECT_FALSE(unit.imu(1).sampling());
}

TEST(SimChipsFieldFaults, FaultsThatCannotBeAppliedAreRefused) {
  Fault f = typical_fault(FaultKind::drdy_spurious, 0, 0);
  f.rate_hz = 0.0;
  EXPECT_THROW(validate(f), std::invalid_argument);
  f = typical_fault(FaultKind::register_corrupt, 0, 0);
  f.register_address = 0x76;
  EXPECT_THROW(validate(f), std::invalid_argument);
  f = typical_fault(FaultKind::stuck_data, 0, 0);
  f.duration = hal::from_seconds(2e6);
  EXPECT_THROW(validate(f), std::invalid_argument);
  for (const FaultKind kind : kAllFaultKinds) {
    EXPECT_NO_THROW(validate(typical_fault(kind, 0, kBothTargets))) << to_string(kind);
    EXPECT_EQ(fault_kind_by_name(to_string(kind)), kind);
  }
  EXPECT_FALSE(fault_kind_by_name("brown_out").has_value());
}

TEST(SimChipsFieldFaults, AClockJumpStepsTheFirmwaresClockAndItsEdgeStampsButNotTheChips) {
  Fault f = typical_fault(FaultKind::clock_jump, 300 * kMs, 0);
  f.step_s = -0.25;
  SimUnit unit(with_fault(f), 3);
  configure_imu(unit.i2c(), 0x68);
  (void)edges_until(unit, 0, 290 * kMs);
  EXPECT_EQ(unit.clock().now(), unit.virtual_clock().now());
  unit.virtual_clock().advance_to(310 * kMs);
  EXPECT_EQ(unit.clock().now(), unit.virtual_clock().now() - 250 * kMs);
  hal::EdgeEvent event{};
  while (unit.line(0).pending_events() > 0) (void)unit.data_ready(0).wait_edge(0, event);  // edges from before
  ASSERT_EQ(unit.data_ready(0).wait_edge(50 * kMs, event), hal::EdgeWait::edge);
  EXPECT_LE(event.timestamp, unit.clock().now());  // stamped on the firmware's clock
  EXPECT_GT(event.timestamp, unit.clock().now() - 10 * kMs);
  unit.clock().sleep_until(unit.clock().now() + 100 * kMs);  // sleeping on it moves the unit on as much
  EXPECT_EQ(unit.virtual_clock().now(), unit.clock().now() + 250 * kMs);
}

}  // namespace
}  // namespace driftless::sim
