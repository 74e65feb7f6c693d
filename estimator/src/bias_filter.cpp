#include "driftless/estimator/bias_filter.hpp"

namespace driftless::est {
template <typename Scalar>
typename BiasFilter<Scalar>::Filters BiasFilter<Scalar>::make(const BiasFilterConfig& config, double sample_interval_s) {
  const auto measurement_variance = static_cast<Scalar>(
      (config.noise_density[0] * config.noise_density[0] + config.noise_density[1] * config.noise_density[1]) /
      sample_interval_s);
  if (config.temperature_coefficient_sigma > 0.0) return Filters(std::in_place_index<1>, config, measurement_variance);
  return Filters(std::in_place_index<0>, config, measurement_variance);
}

template <typename Scalar>
BiasFilter<Scalar>::BiasFilter(const BiasFilterConfig& config, double sample_interval_s)
    : filter_(make(config, sample_interval_s)) {}

template class BiasFilter<double>;
template class BiasFilter<float>;

}  // namespace driftless::est
