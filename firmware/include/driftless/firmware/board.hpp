#pragma once
// What the superloop needs from a board: only hal/ interfaces. The simulated unit, a Linux board
// and a laptop with a USB bridge each build one of these; the loop cannot tell them apart.
#include <array>

#include "driftless/hal/clock.hpp"
#include "driftless/hal/gpio.hpp"
#include "driftless/hal/i2c_bus.hpp"
#include "driftless/hal/pwm.hpp"
#include "driftless/hal/serial.hpp"

namespace driftless::fw {

struct Board {
  hal::I2cBus* i2c = nullptr;
  hal::MonotonicClock* clock = nullptr;
  // The MPU6050 INT pins; null: the loop polls on the clock at the sample period instead.
  std::array<hal::EdgeInput*, 2> data_ready{};
  // The laptop link; null: no stream (a run that only records truth, or a bench).
  hal::ByteStream* link = nullptr;
  // Servo PWM lines (e.g. sysfs PWM); null: channels of the PCA9685 on the I2C bus.
  std::array<hal::PwmOutput*, 2> servo_pwm{};
  // Unix time in µs when `clock` read 0: the origin of MAVLink signing timestamps. 0: the board
  // knows no wall time (timestamps then count from the clock's zero).
  std::uint64_t unix_usec_at_clock_zero = 0;
};

}  // namespace driftless::fw
