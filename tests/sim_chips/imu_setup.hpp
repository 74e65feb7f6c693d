#pragma once
// What a driver does to a simulated unit's MPU-6050 before reading it, for the whole-unit tests.
#include <gtest/gtest.h>

#include <cstdint>

#include "driftless/hal/i2c_bus.hpp"
#include "driftless/sim_hal/mpu6050_registers.hpp"

namespace driftless::sim::testing {

// Reset, wake on the gyro PLL, 200 Hz with DLPF 42 Hz, data-ready on.
inline void configure_imu(hal::I2cBus& bus, std::uint8_t address) {
  using namespace mpu6050;
  ASSERT_EQ(hal::write_register(bus, address, reg::PWR_MGMT_1, bit::DEVICE_RESET), hal::I2cStatus::ok);
  ASSERT_EQ(hal::write_register(bus, address, reg::PWR_MGMT_1, 0x01), hal::I2cStatus::ok);
  ASSERT_EQ(hal::write_register(bus, address, reg::CONFIG, 3), hal::I2cStatus::ok);
  ASSERT_EQ(hal::write_register(bus, address, reg::SMPLRT_DIV, 4), hal::I2cStatus::ok);
  ASSERT_EQ(hal::write_register(bus, address, reg::INT_ENABLE, bit::DATA_RDY), hal::I2cStatus::ok);
}

}  // namespace driftless::sim::testing
