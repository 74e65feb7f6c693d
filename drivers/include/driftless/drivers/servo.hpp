#pragma once
// A hobby servo on any hal::PwmOutput: angle <-> pulse width through per-servo end points,
// linear between them, clamped to the configured travel, optionally reversed.
#include <cstdint>
#include <numbers>
#include <string_view>

#include "driftless/hal/pwm.hpp"

namespace driftless::drv {

struct ServoCalibration {
  // Pulse widths that put the horn at -90 deg and +90 deg. 180-degree hobby servos typically
  // need about 500..2500 us; the RC-standard 1000..2000 us covers only part of their travel.
  std::uint32_t pulse_at_minus90_ns = 500'000;
  std::uint32_t pulse_at_plus90_ns = 2'500'000;
  double min_angle_rad = -std::numbers::pi / 2;  // commands outside [min, max] are clamped
  double max_angle_rad = std::numbers::pi / 2;
  bool reversed = false;  // positive angles towards the -90 deg pulse
  std::uint32_t period_ns = 20'000'000;  // 50 Hz frame
};

enum class ServoStatus : std::uint8_t {
  ok,
  clamped,              // applied, at the nearest travel limit
  invalid_calibration,  // equal end points, a pulse outside (0, period), or min >= max
  invalid_angle,        // NaN or infinite command; nothing applied
  no_angle_commanded,   // enable() before any set_angle(): the servo would jump to an unknown place
  pwm_out_of_range,     // the PWM output refused the period or pulse
  pwm_io_error,
};

std::string_view to_string(ServoStatus status);
// Whether a set_angle() with this status moved the output: ok, or clamped to the travel limit.
constexpr bool command_applied(ServoStatus status) { return status == ServoStatus::ok || status == ServoStatus::clamped; }

ServoStatus validate(const ServoCalibration& calibration);
// Pure mappings; pulse_for_angle clamps to the travel limits first.
std::uint32_t pulse_for_angle(const ServoCalibration& calibration, double angle_rad);
double angle_for_pulse(const ServoCalibration& calibration, std::uint32_t pulse_ns);

struct ServoResult {
  ServoStatus status = ServoStatus::ok;
  double angle_rad = 0.0;     // the angle actually commanded, after clamping
  std::uint32_t pulse_ns = 0;
  // The angle the output's real (quantized) pulse commands: where the servo will go. The
  // firmware de-rotates with this one.
  double applied_angle_rad = 0.0;
};

class Servo {
 public:
  Servo(hal::PwmOutput& output, const ServoCalibration& calibration);

  ServoResult set_angle(double angle_rad);
  // enable() sets the frame period and drives the last commanded pulse; disable() cuts the
  // pulse, so the servo stops holding and stops jittering while the sensor rests.
  ServoStatus enable();
  ServoStatus disable();

  bool enabled() const { return enabled_; }
  bool has_command() const { return has_command_; }
  double commanded_angle_rad() const { return angle_rad_; }
  std::uint32_t commanded_pulse_ns() const { return pulse_ns_; }
  const ServoCalibration& calibration() const { return calibration_; }

 private:
  hal::PwmOutput& output_;
  ServoCalibration calibration_;
  ServoStatus calibration_status_;
  bool enabled_ = false;
  bool has_command_ = false;
  double angle_rad_ = 0.0;
  std::uint32_t pulse_ns_ = 0;
};

}  // namespace driftless::drv
