#include "driftless/estimator/noise_tuner.hpp"

#include <algorithm>
#include <cmath>

namespace driftless::est {
namespace {
// χ²(3) at 0.1 %: a cluster pair of white noise alone passes the motion test 999 times in 1000.
constexpr double kMotionChi2 = 16.27;
// A pair whose difference moved this many times the expected Δ² (summed over the axes) is not
// noise: for white noise χ²(3) exceeds 3·20 with a probability below 10⁻¹¹.
constexpr double kOutlierRatio = 20.0;
// The estimate is held within this factor of the configured density either way: a part is not
// ten times better or worse than its datasheet, and a noise-free input (a perfect simulated
// part) must not leave the filter with no measurement noise at all.
constexpr double kDensityRange = 8.0;
}  // namespace

template <typename Scalar>
NoiseTuner<Scalar>::NoiseTuner(const NoiseTuningConfig& config, double sample_interval_s, double configured_density)
    : config_(config),
      cluster_samples_(static_cast<std::uint32_t>(std::max(2.0, std::round(config.cluster_s / sample_interval_s)))),
      configured_density_(configured_density) {
  cluster_s_ = cluster_samples_ * sample_interval_s;
}

template <typename Scalar>
void NoiseTuner<Scalar>::break_stretch() {
  difference_sum_.setZero();
  mean_sum_.setZero();
  in_cluster_ = 0;
  have_previous_ = false;
}

template <typename Scalar>
double NoiseTuner<Scalar>::running_density() const {
  return std::max(std::sqrt(allan_variance_ * cluster_s_), configured_density_ / kDensityRange);
}

template <typename Scalar>
double NoiseTuner<Scalar>::density() const {
  if (!tuned()) return configured_density_;
  return std::min(running_density(), configured_density_ * kDensityRange);
}

template <typename Scalar>
bool NoiseTuner<Scalar>::add(const Vec3& difference, const Vec3& mean) {
  if (!config_.enabled) return false;
  if (!difference.allFinite() || !mean.allFinite()) {
    break_stretch();
    return false;
  }
  difference_sum_ += difference;
  mean_sum_ += mean;
  if (++in_cluster_ < cluster_samples_) return false;
  const Vec3T<double> difference_mean = difference_sum_.template cast<double>() / cluster_samples_;
  const Vec3T<double> mean_mean = mean_sum_.template cast<double>() / cluster_samples_;
  difference_sum_.setZero();
  mean_sum_.setZero();
  in_cluster_ = 0;
  return add_cluster(difference_mean, mean_mean);
}

template <typename Scalar>
bool NoiseTuner<Scalar>::add_cluster(const Vec3T<double>& difference_mean, const Vec3T<double>& mean_mean) {
  const bool had_previous = have_previous_;
  const Vec3T<double> previous_difference = previous_difference_;
  const Vec3T<double> previous_mean = previous_mean_;
  previous_difference_ = difference_mean;
  previous_mean_ = mean_mean;
  have_previous_ = true;
  if (!had_previous) return false;

  // E[Δ²] per axis of the difference's cluster means is 2N²/τ; of the sensors' mean, a quarter of it.
  // The motion test's scale is the running estimate once a few pairs have made one.
  constexpr std::uint32_t kPairsForScale = 20;
  const double density = pairs_used_ >= kPairsForScale ? running_density() : configured_density_;
  const double expected_difference_step = 2.0 * density * density / cluster_s_;
  const double mean_step_squared = (mean_mean - previous_mean).squaredNorm();
  const double difference_step_squared = (difference_mean - previous_difference).squaredNorm();
  const bool unit_moved = mean_step_squared > kMotionChi2 * 0.25 * expected_difference_step;
  const bool outlier =
      pairs_used_ >= kPairsForScale && difference_step_squared > kOutlierRatio * 3.0 * expected_difference_step;
  if (unit_moved || outlier || !std::isfinite(difference_step_squared) || !std::isfinite(mean_step_squared)) {
    ++pairs_refused_;
    return false;
  }
  const double allan_variance = 0.5 * difference_step_squared / 3.0;
  ++pairs_used_;
  const double weight = 1.0 / static_cast<double>(std::min(pairs_used_, std::max<std::uint32_t>(config_.memory_pairs, 1)));
  allan_variance_ += weight * (allan_variance - allan_variance_);
  return true;
}

template class NoiseTuner<double>;
template class NoiseTuner<float>;

}  // namespace driftless::est
