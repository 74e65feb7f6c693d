#pragma once
// Finds a bias step (a shock) in one filter's innovations. While the filter's model holds, its
// innovations whitened by the innovation covariance (L⁻¹ν, S = LLᵀ) are white with unit variance
// per axis. A bias step adds a mean that lasts: the filter follows a step only over its own time
// constant, tens of seconds, because it expects the biases to wander slowly. The detector keeps
// an exponentially weighted mean of the whitened innovations (time constant `time_constant_s`)
// and the variance that mean would have from white noise alone; it comes on when the mean's
// normalised square, χ² with 3 degrees of freedom without a step, exceeds `threshold`, and goes
// off when it falls below a quarter of that (the mean below half), so one step is one alarm.
// Each axis is clipped at ±`clip` first, so one outlier cannot make an alarm. The estimator feeds it
// only the innovations the χ² gate let through: a gross fault is the gate's and the servo watch's.
#include <cstdint>

#include "driftless/estimator/types.hpp"

namespace driftless::est {

struct StepDetectorConfig {
  double time_constant_s = 2.0;
  // χ²(3) exceeds 50 with probability 8e-11 on white noise; the mean renews itself about once a
  // time constant, so that is one false alarm in some 800 years. At 100 the shock scenario's 2 mg
  // step was seen in 1 unit of 4 (results.md, "Bias steps").
  double threshold = 50.0;
  double clip = 4.0;
  // On each alarm the filter widens its bias covariance by `widen_factor` times the innovations'
  // running mean (FixedBiasFilter::widen_biases), so it re-acquires the stepped bias instead of
  // following it over its own time constant. A σ the size of the step, not the turn-on prior: a
  // wider one makes a transient larger than the step.
  bool widen = true;
  double widen_factor = 2.0;
  // Without a calibration the scale-factor and misalignment errors give each schedule state an
  // innovation mean of its own, which a step detector cannot tell from a step (an uncalibrated lab
  // unit alarmed at every cycle, 2.8 mg and 200 °/h): it runs only with a calibration loaded
  // (EstimatorConfig::calibration_id ≠ 0) unless this is set.
  bool run_uncalibrated = false;
};

// In the estimator's scalar: on a Cortex-M4F double is software, and this runs on every sample.
template <typename Scalar>
class StepDetector {
 public:
  using Vec3 = Vec3T<Scalar>;
  explicit StepDetector(const StepDetectorConfig& config);

  // One innovation, whitened and as it is, `dt_s` after the previous one; returns whether a step
  // is seen now.
  bool update(const Vec3& whitened, const Vec3& innovation, Scalar dt_s);
  void reset();
  // Forgets the mean and ignores the next `seconds` of innovations (counted by update's dt_s):
  // after the gate's own recovery, which has widened the filter for a step above the gate.
  void hold_off(Scalar seconds);

  bool on() const { return on_; }
  Scalar statistic() const { return statistic_; }
  std::uint32_t detections() const { return detections_; }  // times it came on
  // The innovations' running mean in their own units: at an alarm, about the size of the step.
  const Vec3& innovation_mean() const { return innovation_mean_; }

 private:
  // The configuration's figures, converted to the scalar once.
  Scalar time_constant_s_;
  Scalar threshold_;
  Scalar clip_;
  Vec3 mean_ = Vec3::Zero();
  Vec3 innovation_mean_ = Vec3::Zero();
  Scalar mean_variance_ = 0;  // per axis, of `mean_` from unit white noise
  Scalar statistic_ = 0;
  Scalar hold_off_s_ = 0;
  bool on_ = false;
  std::uint32_t detections_ = 0;
};

extern template class StepDetector<double>;
extern template class StepDetector<float>;

}  // namespace driftless::est
