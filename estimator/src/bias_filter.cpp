#include "driftless/estimator/bias_filter.hpp"

namespace driftless::est {
namespace {

template <typename Filter>
std::variant<typename Filter::Biases, typename Filter::BiasesWithTemperature> make_filter(const BiasFilterConfig& config,
                                                                                          double sample_interval_s) {
  using Scalar = typename Filter::Vec3::Scalar;
  const auto measurement_variance = static_cast<Scalar>(
      (config.noise_density[0] * config.noise_density[0] + config.noise_density[1] * config.noise_density[1]) /
      sample_interval_s);
  if (config.temperature_coefficient_sigma > 0.0) {
    return std::variant<typename Filter::Biases, typename Filter::BiasesWithTemperature>(
        std::in_place_index<1>, config, measurement_variance);
  }
  return std::variant<typename Filter::Biases, typename Filter::BiasesWithTemperature>(std::in_place_index<0>, config,
                                                                                        measurement_variance);
}

}  // namespace

template <typename Scalar>
BiasFilter<Scalar>::BiasFilter(const BiasFilterConfig& config, double sample_interval_s)
    : filter_(make_filter<BiasFilter<Scalar>>(config, sample_interval_s)) {}

template class BiasFilter<double>;
template class BiasFilter<float>;

}  // namespace driftless::est
