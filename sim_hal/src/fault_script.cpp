#include "driftless/sim_hal/fault_script.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace driftless::sim {

std::string_view to_string(FaultKind kind) {
  switch (kind) {
    case FaultKind::i2c_nack: return "i2c_nack";
    case FaultKind::sensor_reset: return "sensor_reset";
    case FaultKind::stuck_data: return "stuck_data";
    case FaultKind::fifo_overflow: return "fifo_overflow";
    case FaultKind::servo_stall: return "servo_stall";
    case FaultKind::servo_stop_short: return "servo_stop_short";
    case FaultKind::bias_step: return "bias_step";
    case FaultKind::bus_hang: return "bus_hang";
  }
  return "unknown";
}

void validate(const Fault& fault) {
  const std::string what = "fault " + std::string(to_string(fault.kind)) + ": ";
  if (fault.target != 0 && fault.target != 1) throw std::invalid_argument(what + "target must be 0 or 1");
  if (fault.at < 0) throw std::invalid_argument(what + "negative time");
  if (fault.count < 0) throw std::invalid_argument(what + "negative count");
  if (fault.duration < 0) throw std::invalid_argument(what + "negative duration");
  if (!std::isfinite(fault.magnitude) || !fault.gyro_step_radps.allFinite() || !fault.accel_step_mps2.allFinite()) {
    throw std::invalid_argument(what + "non-finite magnitude or step");
  }
}

}  // namespace driftless::sim
