#include <gtest/gtest.h>

#include "driftless/sim_hal/sim_unit.hpp"
#include "hardware_board.hpp"

namespace driftless::app {
namespace {

TEST(HardwareBoardProbe, TheSimulatedUnitPassesTheProbe) {
  sim::SimUnit unit(sim::SimUnitConfig{}, 5);
  fw::UnitConfig config;
  std::string error;
  EXPECT_TRUE(probe_unit_chips(unit.i2c(), config, "sim", error)) << error;
}

TEST(HardwareBoardProbe, AMissingImuPointsAtWiringAndAd0) {
  sim::SimUnit unit(sim::SimUnitConfig{}, 5);
  fw::UnitConfig config;
  config.imu.address[1] = 0x6A;  // nobody there
  std::string error;
  EXPECT_FALSE(probe_unit_chips(unit.i2c(), config, "/dev/i2c-1", error));
  EXPECT_NE(error.find("MPU6050 2"), std::string::npos) << error;
  EXPECT_NE(error.find("AD0"), std::string::npos) << error;
  EXPECT_NE(error.find("/dev/i2c-1"), std::string::npos) << error;
}

TEST(HardwareBoardProbe, AWrongChipIsNamed) {
  sim::SimUnit unit(sim::SimUnitConfig{}, 5);
  fw::UnitConfig config;
  config.imu.address[0] = 0x40;  // the PCA9685 answers, with its own register contents
  config.imu.address[1] = 0x69;
  std::string error;
  EXPECT_FALSE(probe_unit_chips(unit.i2c(), config, "sim", error));
  EXPECT_NE(error.find("WHO_AM_I"), std::string::npos) << error;
  EXPECT_NE(error.find("not the MPU-6050"), std::string::npos) << error;
}

TEST(HardwareBoardProbe, AMissingPca9685IsReportedOnlyWhenItDrivesTheServos) {
  sim::SimUnit unit(sim::SimUnitConfig{}, 5);
  fw::UnitConfig config;
  config.servo.pca9685_address = 0x41;
  std::string error;
  EXPECT_FALSE(probe_unit_chips(unit.i2c(), config, "sim", error));
  EXPECT_NE(error.find("PCA9685"), std::string::npos) << error;
  config.hardware.pwm = "sysfs";
  error.clear();
  EXPECT_TRUE(probe_unit_chips(unit.i2c(), config, "sim", error)) << error;
}

TEST(HardwareBoardOpen, UnknownBackendIsNamed) {
  std::string error;
  EXPECT_EQ(open_hardware_board("esp32", fw::UnitConfig{}, error), nullptr);
  EXPECT_NE(error.find("esp32"), std::string::npos);
}

TEST(HardwareBoardOpen, LinuxWithoutTheBusSaysHowToEnableIt) {
  fw::UnitConfig config;
  config.hardware.i2c_bus = "/nonexistent/i2c-1";
  std::string error;
  EXPECT_EQ(open_hardware_board("linux", config, error), nullptr);
  EXPECT_NE(error.find("dtparam=i2c_arm=on"), std::string::npos) << error;
}

TEST(HardwareBoardOpen, Mcp2221WithSysfsPwmIsAConfigurationError) {
  fw::UnitConfig config;
  config.hardware.pwm = "sysfs";
  std::string error;
  EXPECT_EQ(open_hardware_board("mcp2221", config, error), nullptr);
  EXPECT_NE(error.find("pca9685"), std::string::npos) << error;
}

}  // namespace
}  // namespace driftless::app
