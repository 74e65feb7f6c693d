#include <gtest/gtest.h>

#include <cerrno>

#include "driftless/hal/linux/i2c_dev_bus.hpp"

namespace driftless::hal::linux_dev {
namespace {

TEST(HardwareI2cErrno, AddressNackErrnosMeanNackAddress) {
  EXPECT_EQ(i2c_status_from_errno(ENXIO), I2cStatus::nack_address);
  EXPECT_EQ(i2c_status_from_errno(EREMOTEIO), I2cStatus::nack_address);
  EXPECT_EQ(i2c_status_from_errno(ENODEV), I2cStatus::nack_address);  // i2c-stub's answer
}

TEST(HardwareI2cErrno, TimeoutAndUnsupportedAndTheRest) {
  EXPECT_EQ(i2c_status_from_errno(0), I2cStatus::ok);
  EXPECT_EQ(i2c_status_from_errno(ETIMEDOUT), I2cStatus::timeout);
  EXPECT_EQ(i2c_status_from_errno(EOPNOTSUPP), I2cStatus::unsupported);
  EXPECT_EQ(i2c_status_from_errno(EIO), I2cStatus::bus_error);
  EXPECT_EQ(i2c_status_from_errno(EAGAIN), I2cStatus::bus_error);  // arbitration lost
  EXPECT_EQ(i2c_status_from_errno(EPROTO), I2cStatus::bus_error);
}

TEST(HardwareI2cOpen, MissingNodeExplainsHowToEnableI2c) {
  std::string error;
  EXPECT_EQ(I2cDevBus::open("/nonexistent/i2c-7", error), nullptr);
  EXPECT_NE(error.find("/nonexistent/i2c-7"), std::string::npos) << error;
  EXPECT_NE(error.find("dtparam=i2c_arm=on"), std::string::npos) << error;
  EXPECT_NE(error.find("raspi-config"), std::string::npos) << error;
}

TEST(HardwareI2cOpen, ANodeThatIsNotI2cDevIsRefused) {
  std::string error;
  EXPECT_EQ(I2cDevBus::open("/dev/null", error), nullptr);
  EXPECT_NE(error.find("not an i2c-dev node"), std::string::npos) << error;
}

}  // namespace
}  // namespace driftless::hal::linux_dev
