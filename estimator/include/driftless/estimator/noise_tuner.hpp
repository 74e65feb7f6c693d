#pragma once
// Finds the white-noise density of one quantity's difference signal (the two sensors, de-rotated,
// subtracted) from the data, so the filter's measurement variance fits the part it runs on
// instead of the datasheet's figure (a real MPU6050's gyro noise is often twice it; a filter
// told half the true noise follows each sample too closely, docs/estimator.md "The noise found in the data").
//
// The Allan variance at a short cluster time τ: within one dwell (both sensors settled, no servo
// commanded in between), consecutive means of n = τ/dt samples differ by Δ, and for white noise of
// density N per axis E[Δ²]/2 = N²/τ. At τ = 0.5 s the bias wander of these parts adds well under
// 1 % (K²τ/3 against N²/τ), the 42 Hz low-pass's correlation between samples is averaged out, and
// the dwell's constant terms (a landing error, a bias) cancel in Δ. Two things that are not the
// noise are kept out: a pair whose two clusters saw the unit's own rate or force change beyond the
// noise (the sensors' mean moved: calibration residuals times motion would leak in), and once an
// estimate exists, a pair far beyond it (a shock, a glitch). Only the sum N1² + N2² is
// observable in the difference, so the caller scales both sensors' configured densities alike.
#include <cstdint>

#include "driftless/estimator/types.hpp"

namespace driftless::est {

struct NoiseTuningConfig {
  bool enabled = true;
  double cluster_s = 0.5;
  // Cluster pairs (each of three axes) before the estimate replaces the configured density:
  // 200 pairs put the density within about ±3 % (1σ), some 30 dwells of 5 s.
  std::uint32_t min_pairs = 200;
  // The running mean becomes an exponential one over this many pairs, so a change (vibration that
  // starts) is followed within some 20 minutes.
  std::uint32_t memory_pairs = 2000;
};

// The samples are summed in the estimator's scalar (on a Cortex-M4F double is software, and the
// sums run on every sample); each cluster's means and everything after them are double.
template <typename Scalar>
class NoiseTuner {
 public:
  using Vec3 = Vec3T<Scalar>;
  // `configured_density`: √(N1² + N2²) of the configuration, the starting point and the scale of
  // the motion test until an estimate exists.
  NoiseTuner(const NoiseTuningConfig& config, double sample_interval_s, double configured_density);

  // The next sample does not continue the current stretch (a servo commanded, a gap, a reset).
  void break_stretch();
  // One sample of a settled dwell: the difference and the two sensors' mean, both in B. Returns
  // true when it completed a cluster pair that was counted.
  bool add(const Vec3& difference, const Vec3& mean);

  // √(N1² + N2²) per axis, units/√Hz: the estimate once min_pairs are counted (held within 1/8 and
  // 8 times the configured), else the configured.
  double density() const;
  bool tuned() const { return pairs_used_ >= config_.min_pairs; }
  double configured_density() const { return configured_density_; }
  std::uint32_t pairs_used() const { return pairs_used_; }
  std::uint32_t pairs_refused() const { return pairs_refused_; }

 private:
  // √(AVAR·τ) of the pairs counted so far, not below the bottom of the range.
  double running_density() const;
  // The cluster just completed, its means against the one before.
  bool add_cluster(const Vec3T<double>& difference_mean, const Vec3T<double>& mean_mean);

  NoiseTuningConfig config_;
  double cluster_s_;
  std::uint32_t cluster_samples_;
  double configured_density_;
  Vec3 difference_sum_ = Vec3::Zero();
  Vec3 mean_sum_ = Vec3::Zero();
  std::uint32_t in_cluster_ = 0;
  bool have_previous_ = false;
  Vec3T<double> previous_difference_ = Vec3T<double>::Zero();
  Vec3T<double> previous_mean_ = Vec3T<double>::Zero();
  double allan_variance_ = 0.0;  // per axis, of the difference at cluster_s_
  std::uint32_t pairs_used_ = 0;
  std::uint32_t pairs_refused_ = 0;
};

extern template class NoiseTuner<double>;
extern template class NoiseTuner<float>;

}  // namespace driftless::est
