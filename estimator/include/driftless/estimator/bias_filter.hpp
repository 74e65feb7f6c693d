#pragma once
// The bias filter the estimator runs for one quantity (gyro or accelerometer): one of the two
// fixed-size filters of fixed_bias_filter.hpp, chosen once from the configuration. With
// temperature_coefficient_sigma > 0 it is the 12-state filter with a temperature coefficient per
// bias, otherwise the 6-state one. Every call goes to that filter; no heap.
#include <cstdint>
#include <variant>

#include "driftless/estimator/bias_filter_config.hpp"
#include "driftless/estimator/fixed_bias_filter.hpp"
#include "driftless/estimator/types.hpp"

namespace driftless::est {

template <typename Scalar>
class BiasFilter {
 public:
  using Vec3 = Vec3T<Scalar>;
  using Mat3 = Mat3T<Scalar>;
  using Vec6 = Vec6T<Scalar>;
  using Mat6 = Mat6T<Scalar>;
  using Biases = FixedBiasFilter<Scalar, false>;
  using BiasesWithTemperature = FixedBiasFilter<Scalar, true>;
  using Filters = std::variant<Biases, BiasesWithTemperature>;

  // `sample_interval_s` sets the per-sample measurement variance from the noise densities.
  BiasFilter(const BiasFilterConfig& config, double sample_interval_s);

  void reset() { visit([](auto& f) { f.reset(); }); }
  void predict(Scalar dt_s) { visit([dt_s](auto& f) { f.predict(dt_s); }); }
  // See FixedBiasFilter::observe_temperature.
  void observe_temperature(int sensor, Scalar temp_c) { visit([&](auto& f) { f.observe_temperature(sensor, temp_c); }); }
  BiasUpdate update(const Vec3& difference, const Mat3& r1, const Mat3& r2) {
    return visit([&](auto& f) { return f.update(difference, r1, r2); });
  }

  bool has_temperature_coefficients() const { return std::holds_alternative<BiasesWithTemperature>(filter_); }
  // The current biases [b1 + k1ΔT1; b2 + k2ΔT2] and their covariance.
  Vec6 state() const { return visit([](const auto& f) { return f.state(); }); }
  Mat6 covariance() const { return visit([](const auto& f) { return f.covariance(); }); }
  Vec3 bias(int sensor) const { return visit([sensor](const auto& f) { return f.bias(sensor); }); }
  Vec3 sigma(int sensor) const { return visit([sensor](const auto& f) { return f.sigma(sensor); }); }
  // Temperature coefficient k_i and its σ (zero without the coefficient states).
  Vec3 temperature_coefficient(int sensor) const { return visit([sensor](const auto& f) { return f.temperature_coefficient(sensor); }); }
  Vec3 temperature_coefficient_sigma(int sensor) const {
    return visit([sensor](const auto& f) { return f.temperature_coefficient_sigma(sensor); });
  }
  Scalar temperature_offset(int sensor) const { return visit([sensor](const auto& f) { return f.temperature_offset(sensor); }); }

  std::uint32_t accepted_updates() const { return visit([](const auto& f) { return f.accepted_updates(); }); }
  std::uint32_t rejected_updates() const { return visit([](const auto& f) { return f.rejected_updates(); }); }
  std::uint32_t recoveries() const { return visit([](const auto& f) { return f.recoveries(); }); }

 private:
  template <typename Call>
  decltype(auto) visit(Call&& call) {
    return std::visit(std::forward<Call>(call), filter_);
  }
  template <typename Call>
  decltype(auto) visit(Call&& call) const {
    return std::visit(std::forward<Call>(call), filter_);
  }

  static Filters make(const BiasFilterConfig& config, double sample_interval_s);

  Filters filter_;
};

extern template class BiasFilter<double>;
extern template class BiasFilter<float>;

}  // namespace driftless::est
