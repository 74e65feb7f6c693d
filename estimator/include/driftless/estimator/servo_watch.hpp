#pragma once
// Watches each servo through what the two sensors disagree on, for the faults the schedule cannot
// show: a servo that moves when it was not commanded (it stalled and now catches up, or slips),
// and one that came to rest far from its command (it stopped short, or never left). Both sensors
// see the same body, so once the biases are known their de-rotated difference is noise; a servo
// turning on its own puts its rate into that difference along its own axis, and a servo resting
// at the wrong angle puts gravity's change into the accelerometer difference (docs/estimator.md,
// "Servo faults").
#include <array>
#include <cstdint>

#include "driftless/estimator/geometry.hpp"

namespace driftless::est {

// A gyro difference along a servo's axis beyond this is that servo turning: no body motion
// makes one sensor turn against the other, and the datasheet's scale error (3 %) times the
// fastest turntable rate (200 °/s) stays below it. A real swing passes it within ~5 ms.
inline constexpr double kUncommandedRateRadps = 0.35;  // 20 °/s
// A mean accelerometer difference beyond this, right after a servo came to rest, is that servo
// resting at the wrong angle: ~6° of tilt at 1 g, four times the uncalibrated end-point spread
// (1.5°) the filter otherwise absorbs; a 10° stop short gives 1.7 m/s² where gravity can show it.
inline constexpr double kMisplacedAccelMps2 = 1.0;
// How long after a servo came to rest its landing is checked.
inline constexpr double kLandingCheckS = 0.2;
// Either threshold is raised to this many of the difference's σ while the biases are unknown.
inline constexpr double kServoWatchSigmas = 6.0;

template <typename Scalar>
class ServoWatch {
 public:
  using Vec3 = Vec3T<Scalar>;

  ServoWatch(const Geometry& geometry, double sample_rate_hz);

  // Servo i was commanded to a new angle (`both`: the other one too, as at start): its landing
  // is checked once it has settled; a servo held out stays out until that check passes.
  void commanded(int servo, bool both);
  void reset();

  // Servo i is left out of the output and the filters: it moved on its own and has not been seen
  // in place since, or it rests far from its command.
  [[nodiscard]] bool holds_out(int servo) const { return held_[static_cast<std::size_t>(servo)]; }

  struct Finding {
    int moved = -1;      // the servo that turned without a command at this sample
    int misplaced = -1;  // the servo whose landing check failed at this sample
  };
  // One sample on which both servos had been at rest for the settle time (held out or not): the
  // corrected signals' differences in B (sensor 1 − sensor 2) and their σ from the bias estimates.
  // A servo found turning is held out; the caller restarts its settle time, after which its
  // landing is checked like a commanded one.
  Finding observe(const Vec3& gyro_difference, const Vec3& accel_difference, Scalar gyro_sigma, Scalar accel_sigma);

  [[nodiscard]] std::uint32_t uncommanded_motions(int servo) const { return moved_count_[static_cast<std::size_t>(servo)]; }
  [[nodiscard]] std::uint32_t misplacements(int servo) const { return misplaced_count_[static_cast<std::size_t>(servo)]; }

 private:
  void arm_landing_check(std::size_t servo);

  std::array<Vec3, kSensorCount> axis_b_;
  int check_samples_;
  std::array<bool, kSensorCount> held_{};
  std::array<bool, kSensorCount> check_pending_{};
  std::array<int, kSensorCount> checked_samples_{};
  std::array<Vec3, kSensorCount> accel_sum_{Vec3::Zero(), Vec3::Zero()};
  std::array<std::uint32_t, kSensorCount> moved_count_{};
  std::array<std::uint32_t, kSensorCount> misplaced_count_{};
};

extern template class ServoWatch<double>;
extern template class ServoWatch<float>;

}  // namespace driftless::est
