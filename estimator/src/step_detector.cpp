#include "driftless/estimator/step_detector.hpp"

#include <algorithm>

namespace driftless::est {

bool StepDetector::update(const Vec3T<double>& whitened, const Vec3T<double>& innovation, double dt_s) {
  if (hold_off_s_ > 0.0) {
    hold_off_s_ -= dt_s;
    return false;
  }
  // Checked before clipping: a clamp may turn NaN into the bound.
  if (!whitened.allFinite() || !innovation.allFinite()) return on_;
  const double weight = std::clamp(dt_s / config_.time_constant_s, 0.0, 1.0);
  const Vec3T<double> clipped = whitened.cwiseMax(-config_.clip).cwiseMin(config_.clip);
  mean_ = (1.0 - weight) * mean_ + weight * clipped;
  // Clipped where the whitened one was, so an outlier moves it no more than the other.
  const Vec3T<double> scale = (whitened.array().abs() > config_.clip).select(clipped.cwiseQuotient(whitened), 1.0);
  innovation_mean_ = (1.0 - weight) * innovation_mean_ + weight * innovation.cwiseProduct(scale);
  // The variance of the weighted mean of unit white noise, exact from the first sample on, so that
  // the first few samples after a reset are judged by what so few can say.
  mean_variance_ = (1.0 - weight) * (1.0 - weight) * mean_variance_ + weight * weight;
  statistic_ = mean_variance_ > 0.0 ? mean_.squaredNorm() / mean_variance_ : 0.0;
  const bool was_on = on_;
  on_ = statistic_ > (was_on ? 0.25 * config_.threshold : config_.threshold);
  if (on_ && !was_on) ++detections_;
  return on_;
}

void StepDetector::hold_off(double seconds) {
  reset();
  hold_off_s_ = seconds;
}

void StepDetector::reset() {
  hold_off_s_ = 0.0;
  mean_.setZero();
  innovation_mean_.setZero();
  mean_variance_ = 0.0;
  statistic_ = 0.0;
  on_ = false;
}

}  // namespace driftless::est
