#pragma once
// The simulated unit's truth for the end-of-run summary: the latest sample, and the mean true
// rate and specific force from a moment on (to set against the mean corrected output).
#include <Eigen/Core>
#include <optional>

#include "driftless/hal/clock.hpp"
#include "driftless/sim_hal/truth.hpp"

namespace driftless::app {

class TruthWindow {
 public:
  void set_boot_time(hal::TimeNs boot) { boot_ns_ = boot; }
  // Means count the samples from `from_s` of unit time on.
  void start_at(double from_s) { from_s_ = from_s; }
  void add(const sim::TruthSample& t) {
    latest_ = t;
    if (t.t_s - hal::to_seconds(boot_ns_) < from_s_) return;
    rate_sum_ += t.omega_b_radps;
    force_sum_ += t.specific_force_b_mps2;
    count_ += 1.0;
  }

  const std::optional<sim::TruthSample>& latest() const { return latest_; }
  Eigen::Vector3d mean_rate() const { return count_ > 0 ? Eigen::Vector3d(rate_sum_ / count_) : Eigen::Vector3d::Zero(); }
  Eigen::Vector3d mean_force() const { return count_ > 0 ? Eigen::Vector3d(force_sum_ / count_) : Eigen::Vector3d::Zero(); }

 private:
  hal::TimeNs boot_ns_ = 0;
  double from_s_ = 1e300;
  std::optional<sim::TruthSample> latest_;
  Eigen::Vector3d rate_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_sum_ = Eigen::Vector3d::Zero();
  double count_ = 0.0;
};

}  // namespace driftless::app
