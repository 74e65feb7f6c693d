// Inside the qemu guest: the hidapi backend on the MCP2221A emulator, which the guest script
// starts on /dev/uhid before these tests run. The kernel enumerates it as 04d8:00dd with a
// hidraw node; the simulated unit behind it answers as two MPU6050s and a PCA9685.
#include <gtest/gtest.h>

#include <array>

#include "driftless/drivers/mpu6050.hpp"
#include "driftless/hal/mcp2221/mcp2221_bus.hpp"
#include "driftless/hal/posix/monotonic_clock.hpp"

namespace driftless::hal::mcp2221 {
namespace {

std::unique_ptr<Mcp2221Bus> open_bridge() {
  std::string error;
  auto bus = Mcp2221Bus::open("", Mcp2221Options{}, error);
  EXPECT_NE(bus, nullptr) << error;
  return bus;
}

TEST(KernelMcp2221, EnumeratedOpenedAndIdentifiesBothImus) {
  auto bus = open_bridge();
  ASSERT_NE(bus, nullptr);
  std::printf("mcp2221: %s at %.0f Hz\n", bus->describe().c_str(), bus->speed_hz());
  for (const std::uint8_t address : std::array<std::uint8_t, 2>{0x68, 0x69}) {
    std::uint8_t who = 0;
    ASSERT_EQ(read_register(*bus, address, 0x75, who), I2cStatus::ok);
    EXPECT_EQ(who, 0x68);
  }
}

TEST(KernelMcp2221, Pca9685RegistersWriteAndReadBack) {
  auto bus = open_bridge();
  ASSERT_NE(bus, nullptr);
  ASSERT_EQ(write_register(*bus, 0x40, 0x00, 0x31), I2cStatus::ok);  // sleep, auto-increment, all-call
  std::array<std::uint8_t, 5> tx{0x06, 0x00, 0x00, 0x33, 0x01};     // LED0: on at 0, off at 0x133
  ASSERT_EQ(bus->write(0x40, tx), I2cStatus::ok);
  std::array<std::uint8_t, 4> rx{};
  ASSERT_EQ(read_registers(*bus, 0x40, 0x06, rx), I2cStatus::ok);
  EXPECT_EQ(rx[2], 0x33);
  EXPECT_EQ(rx[3], 0x01);
}

TEST(KernelMcp2221, NackIsReportedAndTheBridgeRecovers) {
  auto bus = open_bridge();
  ASSERT_NE(bus, nullptr);
  std::uint8_t value = 0;
  EXPECT_EQ(read_register(*bus, 0x50, 0x00, value), I2cStatus::nack_address);
  EXPECT_GE(bus->counters().cancels, 1U);
  std::uint8_t who = 0;
  EXPECT_EQ(read_register(*bus, 0x68, 0x75, who), I2cStatus::ok);
  EXPECT_EQ(who, 0x68);
}

TEST(KernelMcp2221, Mpu6050FifoComesOverInLargeReads) {
  auto bus = open_bridge();
  ASSERT_NE(bus, nullptr);
  posix::SystemMonotonicClock clock;
  drv::Mpu6050 driver(*bus, clock, drv::Mpu6050Config{});
  ASSERT_TRUE(driver.bring_up(2 * kNsPerSecond)) << static_cast<int>(driver.last_fault());
  clock.sleep_until(clock.now() + 200'000'000);
  std::array<drv::ImuSample, 128> samples{};
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) total += driver.poll(samples).samples;
  EXPECT_GE(total, 20U);  // 200 Hz for 0.2 s, read in a few transfers
  std::printf("mcp2221: %zu samples in %llu transfers, %llu reports\n", total,
              static_cast<unsigned long long>(bus->counters().transfers),
              static_cast<unsigned long long>(bus->counters().reports_sent));
}

TEST(KernelMcp2221, UnknownSerialNumberListsThePresentOnes) {
  std::string error;
  EXPECT_EQ(Mcp2221Bus::open("NO-SUCH-SERIAL", Mcp2221Options{}, error), nullptr);
  EXPECT_NE(error.find("NO-SUCH-SERIAL"), std::string::npos) << error;
}

}  // namespace
}  // namespace driftless::hal::mcp2221
