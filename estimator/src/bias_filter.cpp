#include "driftless/estimator/bias_filter.hpp"

namespace driftless::est {
template <typename Scalar>
typename BiasFilter<Scalar>::Filters BiasFilter<Scalar>::make(const BiasFilterConfig& config, double sample_interval_s,
                                                            std::array<double, kSensorCount> landing_sigma_rad) {
  const auto measurement_variance = static_cast<Scalar>(
      (config.noise_density[0] * config.noise_density[0] + config.noise_density[1] * config.noise_density[1]) /
      sample_interval_s);
  const std::array<Scalar, kSensorCount> landing_variance{static_cast<Scalar>(landing_sigma_rad[0] * landing_sigma_rad[0]),
                                                          static_cast<Scalar>(landing_sigma_rad[1] * landing_sigma_rad[1])};
  const bool temperature = config.temperature_coefficient_sigma > 0.0;
  if (landing_sigma_rad[0] > 0.0 || landing_sigma_rad[1] > 0.0) {
    if (temperature) return Filters(std::in_place_index<3>, config, measurement_variance, landing_variance);
    return Filters(std::in_place_index<2>, config, measurement_variance, landing_variance);
  }
  if (temperature) return Filters(std::in_place_index<1>, config, measurement_variance);
  return Filters(std::in_place_index<0>, config, measurement_variance);
}

template <typename Scalar>
BiasFilter<Scalar>::BiasFilter(const BiasFilterConfig& config, double sample_interval_s,
                               std::array<double, kSensorCount> landing_sigma_rad)
    : filter_(make(config, sample_interval_s, landing_sigma_rad)) {}

template class BiasFilter<double>;
template class BiasFilter<float>;

}  // namespace driftless::est
