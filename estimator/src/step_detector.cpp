#include "driftless/estimator/step_detector.hpp"

#include <algorithm>

namespace driftless::est {

template <typename Scalar>
StepDetector<Scalar>::StepDetector(const StepDetectorConfig& config)
    : time_constant_s_(static_cast<Scalar>(config.time_constant_s)),
      threshold_(static_cast<Scalar>(config.threshold)),
      clip_(static_cast<Scalar>(config.clip)) {}

template <typename Scalar>
bool StepDetector<Scalar>::update(const Vec3& whitened, const Vec3& innovation, Scalar dt_s) {
  if (hold_off_s_ > Scalar(0)) {
    hold_off_s_ -= dt_s;
    return false;
  }
  // Checked before clipping: a clamp may turn NaN into the bound.
  if (!whitened.allFinite() || !innovation.allFinite()) return on_;
  const Scalar weight = std::clamp(dt_s / time_constant_s_, Scalar(0), Scalar(1));
  const Vec3 clipped = whitened.cwiseMax(-clip_).cwiseMin(clip_);
  mean_ = (Scalar(1) - weight) * mean_ + weight * clipped;
  // Clipped where the whitened one was, so an outlier moves it no more than the other.
  const Vec3 scale = (whitened.array().abs() > clip_).select(clipped.cwiseQuotient(whitened), Scalar(1));
  innovation_mean_ = (Scalar(1) - weight) * innovation_mean_ + weight * innovation.cwiseProduct(scale);
  // The variance of the weighted mean of unit white noise, exact from the first sample on, so that
  // the first few samples after a reset are judged by what so few can say.
  mean_variance_ = (Scalar(1) - weight) * (Scalar(1) - weight) * mean_variance_ + weight * weight;
  statistic_ = mean_variance_ > Scalar(0) ? mean_.squaredNorm() / mean_variance_ : Scalar(0);
  const bool was_on = on_;
  on_ = statistic_ > (was_on ? Scalar(0.25) * threshold_ : threshold_);
  if (on_ && !was_on) ++detections_;
  return on_;
}

template <typename Scalar>
void StepDetector<Scalar>::hold_off(Scalar seconds) {
  reset();
  hold_off_s_ = seconds;
}

template <typename Scalar>
void StepDetector<Scalar>::reset() {
  hold_off_s_ = Scalar(0);
  mean_.setZero();
  innovation_mean_.setZero();
  mean_variance_ = Scalar(0);
  statistic_ = Scalar(0);
  on_ = false;
}

template class StepDetector<double>;
template class StepDetector<float>;

}  // namespace driftless::est
