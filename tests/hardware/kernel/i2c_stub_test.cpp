// Inside the qemu guest: the i2c-dev backend on the kernel's i2c-stub, loaded with
// chip_addr=0x68,0x69,0x40. i2c-stub offers SMBus only, so this is the I2C-block path.
#include <gtest/gtest.h>

#include <array>
#include <numeric>

#include "driftless/firmware/unit_config.hpp"
#include "driftless/hal/linux/i2c_adapter_lookup.hpp"
#include "driftless/hal/linux/i2c_dev_bus.hpp"
#include "hardware_board.hpp"

namespace driftless::hal::linux_dev {
namespace {

std::unique_ptr<I2cDevBus> open_stub() {
  std::string error;
  const std::string device = resolve_i2c_bus("SMBus stub driver", error);
  EXPECT_FALSE(device.empty()) << error;
  auto bus = I2cDevBus::open(device, error);
  EXPECT_NE(bus, nullptr) << error;
  return bus;
}

TEST(KernelI2cStub, AdapterFoundByNameUsesTheSmbusBlockPath) {
  auto bus = open_stub();
  ASSERT_NE(bus, nullptr);
  EXPECT_EQ(bus->path(), I2cPath::smbus_block);
  EXPECT_EQ(bus->capabilities().max_read_bytes, 32U);
  EXPECT_NE(bus->describe().find("SMBus I2C-block"), std::string::npos) << bus->describe();
  std::printf("i2c-stub: %s\n", bus->describe().c_str());
}

TEST(KernelI2cStub, RegisterWritesReadBackOnAllThreeChips) {
  auto bus = open_stub();
  ASSERT_NE(bus, nullptr);
  const std::array<std::uint8_t, 3> chips{0x68, 0x69, 0x40};
  for (std::size_t i = 0; i < chips.size(); ++i) {
    const auto value = static_cast<std::uint8_t>(0x5A + i);
    ASSERT_EQ(write_register(*bus, chips[i], 0x6B, value), I2cStatus::ok);
  }
  for (std::size_t i = 0; i < chips.size(); ++i) {
    std::uint8_t value = 0;
    ASSERT_EQ(read_register(*bus, chips[i], 0x6B, value), I2cStatus::ok);
    EXPECT_EQ(value, 0x5A + i);
  }
}

TEST(KernelI2cStub, ThirtyTwoByteBlocksGoBothWays) {
  auto bus = open_stub();
  ASSERT_NE(bus, nullptr);
  std::array<std::uint8_t, 33> tx{};
  tx[0] = 0x10;
  std::iota(tx.begin() + 1, tx.end(), std::uint8_t{0xA0});
  ASSERT_EQ(bus->write(0x69, tx), I2cStatus::ok);
  std::array<std::uint8_t, 32> rx{};
  ASSERT_EQ(read_registers(*bus, 0x69, 0x10, rx), I2cStatus::ok);
  EXPECT_TRUE(std::equal(rx.begin(), rx.end(), tx.begin() + 1));
  std::uint8_t two = 0;
  ASSERT_EQ(read_register(*bus, 0x69, 0x11, two), I2cStatus::ok);
  EXPECT_EQ(two, 0xA1);
}

TEST(KernelI2cStub, LongerThanABlockIsRefusedNotTruncated) {
  auto bus = open_stub();
  ASSERT_NE(bus, nullptr);
  std::array<std::uint8_t, 33> rx{};
  EXPECT_EQ(read_registers(*bus, 0x68, 0x00, rx), I2cStatus::unsupported);
}

TEST(KernelI2cStub, AbsentAddressIsANack) {
  auto bus = open_stub();
  ASSERT_NE(bus, nullptr);
  std::uint8_t value = 0;
  EXPECT_EQ(read_register(*bus, 0x50, 0x00, value), I2cStatus::nack_address);
  // i2c-stub answers an empty address with ENODEV, real controllers with ENXIO or EREMOTEIO.
  EXPECT_TRUE(bus->last_errno() == ENODEV || bus->last_errno() == ENXIO) << bus->last_errno();
}

TEST(KernelI2cStub, BoardProbeSeesBlankWhoAmIThenAccepts0x68) {
  auto bus = open_stub();
  ASSERT_NE(bus, nullptr);
  fw::UnitConfig config;
  std::string error;
  ASSERT_EQ(write_register(*bus, 0x68, 0x75, 0x00), I2cStatus::ok);
  EXPECT_FALSE(app::probe_unit_chips(*bus, config, bus->device(), error));
  EXPECT_NE(error.find("WHO_AM_I = 0x00"), std::string::npos) << error;
  // i2c-stub registers are plain storage: give them the MPU6050's identity.
  ASSERT_EQ(write_register(*bus, 0x68, 0x75, 0x68), I2cStatus::ok);
  ASSERT_EQ(write_register(*bus, 0x69, 0x75, 0x68), I2cStatus::ok);
  error.clear();
  EXPECT_TRUE(app::probe_unit_chips(*bus, config, bus->device(), error)) << error;
}

}  // namespace
}  // namespace driftless::hal::linux_dev
