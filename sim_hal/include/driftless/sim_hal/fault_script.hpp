#pragma once
// Faults injected into the simulated unit at scripted times. The chip models handle the bus
// and register faults, the physics handles the servo and bias faults.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "driftless/hal/clock.hpp"

namespace driftless::sim {

enum class FaultKind {
  i2c_nack,          // the sensor NACKs its next `count` transactions
  sensor_reset,      // the sensor returns to power-on register defaults (brown-out)
  stuck_data,        // output registers and FIFO stop updating for `duration`
  fifo_overflow,     // the FIFO is filled to overflow at once
  servo_stall,       // the servo stops where it is for `duration`
  servo_stop_short,  // the servo's next moves end `magnitude` rad short of the target
  bias_step,         // a shock: the sensor's bias steps by gyro_step/accel_step, in S_i
  bus_hang,          // the sensor's next transaction does not return for `duration` of real
                     // (wall-clock) time: a driver stuck in the kernel, a slave holding SCL
  bus_low,           // SDA held low for `duration`: every transaction on the bus, to any chip, fails
  wrong_whoami,      // another chip answers at the sensor's address: WHO_AM_I reads `who_am_i`
                     // for `duration`
  register_corrupt,  // an upset: the sensor's register `register_address` has `xor_mask` flipped
  pwm_gone,          // the PCA9685 loses power: outputs off at once, no answer for `duration`,
                     // then back at its power-on defaults (asleep, every channel off)
  drdy_missing,      // the sensor's data-ready line delivers no edge for `duration`
  drdy_spurious,     // edges on the sensor's data-ready line that no sample raised, at `rate_hz`
                     // on average for `duration` (crosstalk, a loose wire)
  clock_jump,        // the firmware's clock steps by `step_s` (negative: back, as a timer that
                     // slipped or was set back); the chips keep their time
};

// Fault::target for the sensor and servo kinds: both of them at once.
inline constexpr int kBothTargets = 2;

struct Fault {
  hal::TimeNs at = 0;
  FaultKind kind = FaultKind::i2c_nack;
  int target = 0;                    // sensor or servo index: 0, 1 or kBothTargets
  int count = 1;                     // i2c_nack: transactions refused
  hal::TimeNs duration = 0;          // the kinds that last; bus_hang: wall-clock time
  double magnitude = 0.0;            // servo_stop_short: rad
  Eigen::Vector3d gyro_step_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_step_mps2 = Eigen::Vector3d::Zero();
  std::uint8_t who_am_i = 0x70;          // wrong_whoami: an MPU-6500's identity
  std::uint8_t register_address = 0x1B;  // register_corrupt: GYRO_CONFIG ...
  std::uint8_t xor_mask = 0x18;          // ... with both FS_SEL bits flipped: ±250 becomes ±2000 °/s
  double rate_hz = 500.0;                // drdy_spurious
  double step_s = 1.0;                   // clock_jump
};

using FaultScript = std::vector<Fault>;

inline constexpr std::array kAllFaultKinds{
    FaultKind::i2c_nack,     FaultKind::sensor_reset,     FaultKind::stuck_data, FaultKind::fifo_overflow,
    FaultKind::servo_stall,  FaultKind::servo_stop_short, FaultKind::bias_step,  FaultKind::bus_hang,
    FaultKind::bus_low,      FaultKind::wrong_whoami,     FaultKind::register_corrupt, FaultKind::pwm_gone,
    FaultKind::drdy_missing, FaultKind::drdy_spurious, FaultKind::clock_jump};

std::string_view to_string(FaultKind kind);
std::optional<FaultKind> fault_kind_by_name(std::string_view name);
// Whether the kind lasts for Fault::duration, and whether it acts on the whole bus (no target).
bool lasts(FaultKind kind);
bool bus_wide(FaultKind kind);
// Throws std::invalid_argument for a fault that cannot be applied (target not 0, 1 or both,
// negative time, count or duration, non-finite magnitude or steps, a rate not above 0, a
// register outside the chip's map).
void validate(const Fault& fault);

}  // namespace driftless::sim
