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
    case FaultKind::bus_low: return "bus_low";
    case FaultKind::wrong_whoami: return "wrong_whoami";
    case FaultKind::register_corrupt: return "register_corrupt";
    case FaultKind::pwm_gone: return "pwm_gone";
    case FaultKind::drdy_missing: return "drdy_missing";
    case FaultKind::drdy_spurious: return "drdy_spurious";
    case FaultKind::clock_jump: return "clock_jump";
  }
  return "unknown";
}

std::optional<FaultKind> fault_kind_by_name(std::string_view name) {
  for (const FaultKind kind : kAllFaultKinds) {
    if (to_string(kind) == name) return kind;
  }
  return std::nullopt;
}

bool lasts(FaultKind kind) {
  switch (kind) {
    case FaultKind::stuck_data:
    case FaultKind::servo_stall:
    case FaultKind::bus_hang:
    case FaultKind::bus_low:
    case FaultKind::wrong_whoami:
    case FaultKind::pwm_gone:
    case FaultKind::drdy_missing:
    case FaultKind::drdy_spurious: return true;
    default: return false;
  }
}

bool bus_wide(FaultKind kind) {
  return kind == FaultKind::bus_low || kind == FaultKind::pwm_gone || kind == FaultKind::clock_jump;
}

void validate(const Fault& fault) {
  const std::string what = "fault " + std::string(to_string(fault.kind)) + ": ";
  if (fault.target != 0 && fault.target != 1 && fault.target != kBothTargets)
    throw std::invalid_argument(what + "target must be 0, 1 or both");
  if (fault.at < 0) throw std::invalid_argument(what + "negative time");
  if (fault.count < 0) throw std::invalid_argument(what + "negative count");
  if (fault.duration < 0) throw std::invalid_argument(what + "negative duration");
  // So that at + duration stays far inside the clock's range.
  constexpr hal::TimeNs kLongest = 1'000'000 * hal::kNsPerSecond;
  if (fault.at > kLongest || fault.duration > kLongest) throw std::invalid_argument(what + "time or duration above 1e6 s");
  if (!std::isfinite(fault.magnitude) || !fault.gyro_step_radps.allFinite() || !fault.accel_step_mps2.allFinite()) {
    throw std::invalid_argument(what + "non-finite magnitude or step");
  }
  if (!(std::abs(fault.step_s) <= 1e6)) throw std::invalid_argument(what + "clock step must be finite and at most 1e6 s");
  if (!(fault.rate_hz > 0.0 && fault.rate_hz <= 1e5)) throw std::invalid_argument(what + "rate must be above 0 and at most 100 kHz");
  // The MPU-6050's register map ends at WHO_AM_I (0x75).
  if (fault.register_address > 0x75) throw std::invalid_argument(what + "register outside the MPU-6050's map (0x00..0x75)");
}

}  // namespace driftless::sim
