// The MCP2221A backend against the chip model in front of the simulated unit's bus: the same
// lockstep protocol the uhid emulator serves to the kernel in the `kernel` test.
#include <gtest/gtest.h>

#include <array>
#include <numeric>
#include <vector>

#include "driftless/drivers/mpu6050.hpp"
#include "driftless/hal/mcp2221/mcp2221_bus.hpp"
#include "driftless/sim_hal/sim_unit.hpp"
#include "mcp2221_chip_model.hpp"
#include "model_transport.hpp"

namespace driftless::test {
namespace {

class HardwareMcp2221Bus : public ::testing::Test {
 protected:
  HardwareMcp2221Bus() : unit(config(), 3), chip(unit.i2c()) {}

  static sim::SimUnitConfig config() {
    sim::SimUnitConfig c;
    c.bus.capabilities = hal::I2cCapabilities{65535, 65535, true};
    return c;
  }

  std::unique_ptr<hal::mcp2221::Mcp2221Bus> attach(int speed_hz = 400000) {
    auto transport = std::make_unique<ModelTransport>(chip);
    transport_ = transport.get();
    hal::mcp2221::Mcp2221Options options;
    options.speed_hz = speed_hz;
    options.response_timeout_ms = 5;
    std::string error;
    auto bus = hal::mcp2221::Mcp2221Bus::attach(std::move(transport), options, "model", error);
    EXPECT_NE(bus, nullptr) << error;
    return bus;
  }

  sim::SimUnit unit;
  Mcp2221ChipModel chip;
  ModelTransport* transport_ = nullptr;
};

TEST_F(HardwareMcp2221Bus, AttachSetsTheSpeedDivider) {
  auto bus = attach(400000);
  ASSERT_NE(bus, nullptr);
  EXPECT_EQ(chip.divider(), 27);
  EXPECT_DOUBLE_EQ(bus->speed_hz(), 400000.0);
  EXPECT_EQ(bus->capabilities().max_read_bytes, 65535U);
  EXPECT_TRUE(bus->capabilities().combined_write_read);
}

TEST_F(HardwareMcp2221Bus, ReadsWhoAmIOfBothImusThroughTheBridge) {
  auto bus = attach();
  ASSERT_NE(bus, nullptr);
  for (const std::uint8_t address : std::array<std::uint8_t, 2>{0x68, 0x69}) {
    std::uint8_t who = 0;
    ASSERT_EQ(hal::read_register(*bus, address, 0x75, who), hal::I2cStatus::ok);
    EXPECT_EQ(who, 0x68);
  }
}

TEST_F(HardwareMcp2221Bus, LongWriteAndReadSpanSeveralReports) {
  auto bus = attach();
  ASSERT_NE(bus, nullptr);
  ASSERT_EQ(hal::write_register(*bus, 0x40, 0x00, 0x30), hal::I2cStatus::ok);  // MODE1: sleep, auto-increment
  std::vector<std::uint8_t> tx(1 + 64);
  tx[0] = 0x06;  // LED0_ON_L: 16 channels x 4 registers follow
  for (std::size_t i = 1; i < tx.size(); ++i) tx[i] = static_cast<std::uint8_t>(i % 2 == 0 ? i % 16 : 3 * i);
  const std::uint64_t reports_before = bus->counters().reports_sent;
  ASSERT_EQ(bus->write(0x40, tx), hal::I2cStatus::ok);
  std::vector<std::uint8_t> back(64);
  ASSERT_EQ(hal::read_registers(*bus, 0x40, 0x06, back), hal::I2cStatus::ok);
  EXPECT_TRUE(std::equal(back.begin(), back.end(), tx.begin() + 1));
  EXPECT_EQ(chip.stats().largest_read, 64U);  // one bus transaction for the whole read
  // 65 bytes = 2 write reports + status poll, then 1 write + 1 read + 2 get-data reports.
  EXPECT_GE(bus->counters().reports_sent - reports_before, 7U);
}

TEST_F(HardwareMcp2221Bus, AbsentAddressNacksAndTheCancelFreesTheEngine) {
  auto bus = attach();
  ASSERT_NE(bus, nullptr);
  std::uint8_t value = 0;
  EXPECT_EQ(hal::read_register(*bus, 0x50, 0x00, value), hal::I2cStatus::nack_address);
  const std::array<std::uint8_t, 2> tx{0x01, 0x02};
  EXPECT_EQ(bus->write(0x51, tx), hal::I2cStatus::nack_address);
  EXPECT_EQ(chip.stats().cancels, bus->counters().cancels);
  EXPECT_GE(bus->counters().cancels, 2U);
  EXPECT_EQ(chip.engine_state(), hal::mcp2221::engine_state::idle);
  std::uint8_t who = 0;
  EXPECT_EQ(hal::read_register(*bus, 0x68, 0x75, who), hal::I2cStatus::ok);
  EXPECT_EQ(who, 0x68);
}

TEST_F(HardwareMcp2221Bus, SlowGetDataIsPolledUntilTheBytesArrive) {
  auto bus = attach();
  ASSERT_NE(bus, nullptr);
  chip.set_get_data_latency(3);
  std::uint8_t who = 0;
  ASSERT_EQ(hal::read_register(*bus, 0x69, 0x75, who), hal::I2cStatus::ok);
  EXPECT_EQ(who, 0x68);
}

TEST_F(HardwareMcp2221Bus, LostResponseTimesOutAndItsLateArrivalIsNotTakenForTheNext) {
  auto bus = attach();
  ASSERT_NE(bus, nullptr);
  ASSERT_EQ(hal::write_register(*bus, 0x40, 0x00, 0x30), hal::I2cStatus::ok);
  transport_->withhold_next = 1;
  std::uint8_t value = 0;
  EXPECT_EQ(hal::read_register(*bus, 0x40, 0x00, value), hal::I2cStatus::timeout);
  EXPECT_GE(bus->counters().timeouts, 1U);
  transport_->release_withheld_late = true;
  ASSERT_EQ(hal::read_register(*bus, 0x40, 0x00, value), hal::I2cStatus::ok);
  EXPECT_EQ(value, 0x30);
  EXPECT_GE(bus->counters().stray_reports, 1U);
}

TEST_F(HardwareMcp2221Bus, ShapesTheBridgeCannotDoAreRefused) {
  auto bus = attach();
  ASSERT_NE(bus, nullptr);
  EXPECT_EQ(bus->transfer(0x68, {}, {}), hal::I2cStatus::unsupported);
  EXPECT_EQ(bus->transfer(0x80, std::array<std::uint8_t, 1>{0}, {}), hal::I2cStatus::unsupported);
}

TEST_F(HardwareMcp2221Bus, SpeedOutsideTheBridgeRangeIsAnError) {
  std::string error;
  hal::mcp2221::Mcp2221Options options;
  options.speed_hz = 1'000'000;
  EXPECT_EQ(hal::mcp2221::Mcp2221Bus::attach(std::make_unique<ModelTransport>(chip), options, "model", error), nullptr);
  EXPECT_NE(error.find("47000"), std::string::npos) << error;
}

TEST_F(HardwareMcp2221Bus, Mpu6050DriverReadsItsFifoInOneTransactionPerBurst) {
  auto bus = attach();
  ASSERT_NE(bus, nullptr);
  drv::Mpu6050Config imu;
  drv::Mpu6050 driver(*bus, unit.clock(), imu);
  ASSERT_TRUE(driver.bring_up(hal::kNsPerSecond)) << static_cast<int>(driver.last_fault());
  unit.clock().sleep_until(unit.clock().now() + 100'000'000);  // ~20 samples of 14 bytes queue up
  std::array<drv::ImuSample, 64> samples{};
  const auto result = driver.poll(samples);
  EXPECT_GE(result.samples, 15U);
  EXPECT_GE(chip.stats().largest_read, 15U * 14U);  // the whole backlog in one read
  // At rest and level the sensor feels about +1 g along its z axis.
  EXPECT_NEAR(samples[0].accel_mps2[2], 9.8, 1.5);
}

}  // namespace
}  // namespace driftless::test
