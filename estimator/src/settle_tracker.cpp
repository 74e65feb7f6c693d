#include "driftless/estimator/settle_tracker.hpp"

namespace driftless::est {

std::array<bool, kSensorCount> SettleTracker::update(double t_s, const std::array<double, kSensorCount>& command_rad) {
  std::array<bool, kSensorCount> settled{};
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    // The first command counts as a change: where the servo was before start is unknown.
    commanded_[i] = !started_ || command_rad[i] != last_command_[i];
    if (commanded_[i]) {
      last_command_[i] = command_rad[i];
      changed_at_s_[i] = t_s;
    }
    settled[i] = t_s - changed_at_s_[i] >= settle_s_;
  }
  started_ = true;
  return settled;
}

}  // namespace driftless::est
