#include "driftless/estimator/servo_watch.hpp"

#include <algorithm>
#include <cmath>

namespace driftless::est {

template <typename Scalar>
ServoWatch<Scalar>::ServoWatch(const Geometry& geometry, double sample_rate_hz)
    : axis_b_{geometry.axis[0].cast<Scalar>(), geometry.axis[1].cast<Scalar>()},
      check_samples_(std::max(1, static_cast<int>(std::lround(kLandingCheckS * sample_rate_hz)))) {}

template <typename Scalar>
void ServoWatch<Scalar>::commanded(int servo, bool both) {
  const auto i = static_cast<std::size_t>(servo);
  // With both moving (start-up) a bad difference could be either's: nothing to check, and no
  // reason to keep either out. Otherwise a servo held out stays out until its landing passes.
  if (both) held_[i] = false;
  if (both) check_pending_[i] = false;
  else arm_landing_check(i);
}

template <typename Scalar>
void ServoWatch<Scalar>::arm_landing_check(std::size_t servo) {
  check_pending_[servo] = true;
  checked_samples_[servo] = 0;
  accel_sum_[servo].setZero();
}

template <typename Scalar>
void ServoWatch<Scalar>::reset() {
  held_ = {};
  check_pending_ = {};
  checked_samples_ = {};
}

template <typename Scalar>
typename ServoWatch<Scalar>::Finding ServoWatch<Scalar>::observe(const Vec3& gyro_difference, const Vec3& accel_difference,
                                                                 Scalar gyro_sigma, Scalar accel_sigma) {
  Finding finding;
  // Servo 1 turning adds its rate along +u1 to the difference, servo 2 along −u2: the larger
  // projection says which.
  const Scalar rate_limit = std::max(static_cast<Scalar>(kUncommandedRateRadps), static_cast<Scalar>(kServoWatchSigmas) * gyro_sigma);
  const Scalar along1 = std::abs(gyro_difference.dot(axis_b_[0]));
  const Scalar along2 = std::abs(gyro_difference.dot(axis_b_[1]));
  if (std::max(along1, along2) > rate_limit) {
    finding.moved = along1 >= along2 ? 0 : 1;
    const auto i = static_cast<std::size_t>(finding.moved);
    ++moved_count_[i];
    held_[i] = true;
    // Out until it has come to rest (the caller restarts its settle time) and its landing passed.
    arm_landing_check(i);
    return finding;
  }
  const Scalar accel_limit = std::max(static_cast<Scalar>(kMisplacedAccelMps2), static_cast<Scalar>(kServoWatchSigmas) * accel_sigma);
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    if (!check_pending_[i]) continue;
    // While the other servo is out, a bad difference could be its doing: no verdict on this one.
    if (held_[1 - i]) {
      check_pending_[i] = false;
      continue;
    }
    accel_sum_[i] += accel_difference;
    if (++checked_samples_[i] < check_samples_) continue;
    check_pending_[i] = false;
    if ((accel_sum_[i] / static_cast<Scalar>(checked_samples_[i])).norm() > accel_limit) {
      finding.misplaced = static_cast<int>(i);
      ++misplaced_count_[i];
      held_[i] = true;
    } else {
      held_[i] = false;  // seen in place: back in the output
    }
  }
  return finding;
}

template class ServoWatch<double>;
template class ServoWatch<float>;

}  // namespace driftless::est
