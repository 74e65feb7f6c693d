#pragma once
// Decides from the commanded angles alone whether each sensor is settled: its command has been
// unchanged for at least settle_s. The firmware and offline replay both run this on the same
// (t, command) pairs, so they agree bit for bit on which samples update the filter.
#include <array>

#include "driftless/estimator/types.hpp"

namespace driftless::est {

class SettleTracker {
 public:
  explicit SettleTracker(double settle_s) : settle_s_(settle_s) {}

  std::array<bool, kSensorCount> update(double t_s, const std::array<double, kSensorCount>& command_rad);
  void reset() { started_ = false; }
  // Sensor i's servo was seen moving at t_s without a command: it settles again from there.
  void restart(int sensor, double t_s) { changed_at_s_[static_cast<std::size_t>(sensor)] = t_s; }
  // Whether sensor i's command changed at the last update() (the first command counts).
  bool commanded(int sensor) const { return commanded_[static_cast<std::size_t>(sensor)]; }

 private:
  double settle_s_;
  bool started_ = false;
  std::array<double, kSensorCount> last_command_{};
  std::array<double, kSensorCount> changed_at_s_{};
  std::array<bool, kSensorCount> commanded_{};
};

}  // namespace driftless::est
