#pragma once
// What a person reads at the end of a run: how much data moved and was lost, what the filter
// did, and on the simulated unit how the bias estimates compare with the truth.
#include <optional>
#include <string>

#include "driftless/firmware/superloop.hpp"
#include "truth_window.hpp"

namespace driftless::app {

// Sums the combined output over the second half of the run, where the filter has converged.
class OutputAverager final : public fw::SampleObserver {
 public:
  explicit OutputAverager(double from_s) : from_s_(from_s) {}
  void on_sample(const fw::StreamSample& sample, const fw::UnitEstimatorOutput& out) override;
  Eigen::Vector3d mean_gyro() const { return count_ > 0 ? Eigen::Vector3d(gyro_ / count_) : Eigen::Vector3d::Zero(); }
  Eigen::Vector3d mean_accel() const { return count_ > 0 ? Eigen::Vector3d(accel_ / count_) : Eigen::Vector3d::Zero(); }
  double count() const { return count_; }

 private:
  double from_s_;
  Eigen::Vector3d gyro_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ = Eigen::Vector3d::Zero();
  double count_ = 0.0;
};

struct RunFacts {
  std::string title;          // e.g. "lab scenario, datasheet sensors, seed 1"
  std::string calibration;    // which calibration the estimator ran with
  double unit_seconds = 0.0;  // time the unit ran
  double wall_seconds = 0.0;
  std::uint64_t frames_recorded = 0;
  std::uint64_t link_stalls = 0;
};

// `truth` null: a hardware run, no comparison with the truth.
std::string format_summary(const RunFacts& facts, const fw::Superloop& loop, const OutputAverager& averager,
                           const TruthWindow* truth);

}  // namespace driftless::app
