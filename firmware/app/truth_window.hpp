#pragma once
// The simulated unit's truth for the end-of-run summary: the latest samples, and the mean true
// rate and specific force from a moment on (to set against the mean corrected output).
#include <Eigen/Core>
#include <deque>
#include <optional>

#include "driftless/hal/clock.hpp"
#include "driftless/sim_board/filter_bias_truth.hpp"
#include "driftless/sim_hal/truth.hpp"

namespace driftless::app {

class TruthWindow {
 public:
  void set_boot_time(hal::TimeNs boot) { boot_ns_ = boot; }
  // Means count the samples from `from_s` of unit time on.
  void start_at(double from_s) { from_s_ = from_s; }
  void add(const sim::TruthSample& t) {
    latest_ = t;
    recent_.push_back(t);
    if (recent_.size() > kRecentSamples) recent_.pop_front();
    if (t.t_s - hal::to_seconds(boot_ns_) < from_s_) return;
    rate_sum_ += t.omega_b_radps;
    force_sum_ += t.specific_force_b_mps2;
    count_ += 1.0;
  }

  const std::optional<sim::TruthSample>& latest() const { return latest_; }
  // What each bias filter should hold at the latest moment it is defined (both servos at rest at
  // an end), within the last samples kept: the truth its estimates compare with.
  void set_filter_bias_truth(const simboard::FilterBiasTruth& mapping) { mapping_ = mapping; }
  std::optional<simboard::FilterBias> latest_filter_bias() const {
    if (!mapping_) return std::nullopt;
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
      if (auto bias = mapping_->at(*it)) return bias;
    }
    return std::nullopt;
  }
  Eigen::Vector3d mean_rate() const { return count_ > 0 ? Eigen::Vector3d(rate_sum_ / count_) : Eigen::Vector3d::Zero(); }
  Eigen::Vector3d mean_force() const { return count_ > 0 ? Eigen::Vector3d(force_sum_ / count_) : Eigen::Vector3d::Zero(); }

 private:
  hal::TimeNs boot_ns_ = 0;
  double from_s_ = 1e300;
  // A few seconds at 200 Hz: longer than a servo move, so a settled sample is among them.
  static constexpr std::size_t kRecentSamples = 1000;
  std::optional<sim::TruthSample> latest_;
  std::deque<sim::TruthSample> recent_;
  std::optional<simboard::FilterBiasTruth> mapping_;
  Eigen::Vector3d rate_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_sum_ = Eigen::Vector3d::Zero();
  double count_ = 0.0;
};

}  // namespace driftless::app
