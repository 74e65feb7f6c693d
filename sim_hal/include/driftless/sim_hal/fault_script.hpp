#pragma once
// Faults injected into the simulated unit at scripted times. The chip models handle the bus
// and register faults, the physics handles the servo and bias faults.
#include <Eigen/Core>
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
};

struct Fault {
  hal::TimeNs at = 0;
  FaultKind kind = FaultKind::i2c_nack;
  int target = 0;                    // sensor or servo index: 0 or 1
  int count = 1;                     // i2c_nack: transactions refused
  hal::TimeNs duration = 0;          // stuck_data, servo_stall; bus_hang: wall-clock time
  double magnitude = 0.0;            // servo_stop_short: rad
  Eigen::Vector3d gyro_step_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_step_mps2 = Eigen::Vector3d::Zero();
};

using FaultScript = std::vector<Fault>;

std::string_view to_string(FaultKind kind);
// Throws std::invalid_argument for a fault that cannot be applied (target not 0/1, negative
// time, count or duration, non-finite magnitude or steps).
void validate(const Fault& fault);

}  // namespace driftless::sim
