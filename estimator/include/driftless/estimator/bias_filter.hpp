#pragma once
// The bias filter the estimator runs for one quantity (gyro or accelerometer): one of the
// fixed-size filters of fixed_bias_filter.hpp, chosen once from the configuration. With
// temperature_coefficient_sigma > 0 each bias has a temperature coefficient (12 states, else 6);
// with a landing σ > 0 two landing-angle states follow. Every call goes to that filter; no heap.
#include <cstdint>
#include <type_traits>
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
  using Biases = FixedBiasFilter<Scalar, false, false>;
  using BiasesWithTemperature = FixedBiasFilter<Scalar, true, false>;
  using BiasesWithLanding = FixedBiasFilter<Scalar, false, true>;
  using BiasesWithTemperatureAndLanding = FixedBiasFilter<Scalar, true, true>;
  using Filters = std::variant<Biases, BiasesWithTemperature, BiasesWithLanding, BiasesWithTemperatureAndLanding>;
  using LandingColumns = typename Biases::LandingColumns;

  // `sample_interval_s` sets the per-sample measurement variance from the noise densities;
  // `landing_sigma_rad` (per servo) > 0 adds the landing-angle states with that σ per move.
  BiasFilter(const BiasFilterConfig& config, double sample_interval_s,
             std::array<double, kSensorCount> landing_sigma_rad = {0.0, 0.0});

  void reset() { visit([](auto& f) { f.reset(); }); }
  void predict(Scalar dt_s) { visit([dt_s](auto& f) { f.predict(dt_s); }); }
  // See FixedBiasFilter::observe_temperature.
  void observe_temperature(int sensor, Scalar temp_c) { visit([&](auto& f) { f.observe_temperature(sensor, temp_c); }); }
  BiasUpdateT<Scalar> update(const Vec3& difference, const Mat3& r1, const Mat3& r2,
                    const LandingColumns& landing_columns = LandingColumns::Zero()) {
    return visit([&](auto& f) { return f.update(difference, r1, r2, landing_columns); });
  }
  void renew_landing(int sensor) { visit([sensor](auto& f) { f.renew_landing(sensor); }); }
  // See FixedBiasFilter::widen_biases.
  void widen_biases(Scalar sigma) { visit([sigma](auto& f) { f.widen_biases(sigma); }); }
  void observe_landing(const Vec3& residual, const LandingColumns& columns, const Mat3& noise) {
    visit([&](auto& f) { f.observe_landing(residual, columns, noise); });
  }
  Scalar measurement_variance() const { return visit([](const auto& f) { return f.measurement_variance(); }); }
  void set_measurement_variance(Scalar variance) { visit([variance](auto& f) { f.set_measurement_variance(variance); }); }

  bool has_temperature_coefficients() const {
    return visit([](const auto& f) { return std::decay_t<decltype(f)>::kTemperatureCoefficients; });
  }
  bool has_landing_angles() const {
    return visit([](const auto& f) { return std::decay_t<decltype(f)>::kLandingAngles; });
  }
  // δ̂_i and its σ, rad (zero without landing angles).
  Scalar landing_angle(int sensor) const { return visit([sensor](const auto& f) { return f.landing_angle(sensor); }); }
  Scalar landing_sigma(int sensor) const { return visit([sensor](const auto& f) { return f.landing_sigma(sensor); }); }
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

  static Filters make(const BiasFilterConfig& config, double sample_interval_s, std::array<double, kSensorCount> landing_sigma_rad);

  Filters filter_;
};

extern template class BiasFilter<double>;
extern template class BiasFilter<float>;

}  // namespace driftless::est
