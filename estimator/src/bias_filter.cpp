#include "driftless/estimator/bias_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace driftless::est {

template <typename Scalar>
BiasFilter<Scalar>::BiasFilter(const BiasFilterConfig& config, double sample_interval_s)
    : config_(config),
      thermal_(config.temperature_coefficient_sigma > 0.0),
      measurement_variance_(static_cast<Scalar>(
          (config.noise_density[0] * config.noise_density[0] + config.noise_density[1] * config.noise_density[1]) /
          sample_interval_s)) {
  reset();
}

template <typename Scalar>
void BiasFilter<Scalar>::reset() {
  const auto bias_variance = static_cast<Scalar>(config_.initial_sigma * config_.initial_sigma);
  x_.setZero();
  p_ = Mat6::Identity() * bias_variance;
  xt_.setZero();
  pt_.setZero();
  pt_.diagonal().template head<6>().setConstant(bias_variance);
  pt_.diagonal().template tail<6>().setConstant(
      static_cast<Scalar>(config_.temperature_coefficient_sigma * config_.temperature_coefficient_sigma));
  // A new reference with the coefficients forgotten: b alone is the bias at the next reading.
  have_reference_ = {false, false};
  delta_t_ = {Scalar(0), Scalar(0)};
  consecutive_rejections_ = 0;
}

template <typename Scalar>
void BiasFilter<Scalar>::observe_temperature(int sensor, Scalar temp_c) {
  if (!thermal_ || !std::isfinite(temp_c)) return;
  const auto k = static_cast<std::size_t>(sensor);
  if (!have_reference_[k]) {
    reference_c_[k] = temp_c;
    have_reference_[k] = true;
  }
  delta_t_[k] = temp_c - reference_c_[k];
}

template <typename Scalar>
template <int N>
void BiasFilter<Scalar>::predict_states(Eigen::Matrix<Scalar, N, 1>& x, Eigen::Matrix<Scalar, N, N>& p,
                                        Scalar dt_s) const {
  for (int sensor = 0; sensor < kSensorCount; ++sensor) {
    const auto k = static_cast<Scalar>(config_.bias_random_walk[static_cast<std::size_t>(sensor)]);
    const int first = 3 * sensor;
    if (config_.bias_correlation_time_s > 0.0) {
      const auto tau = static_cast<Scalar>(config_.bias_correlation_time_s);
      const Scalar phi = std::exp(-dt_s / tau);
      const Scalar steady_variance = k * k * tau / Scalar(2);
      x.template segment<3>(first) *= phi;
      p.template middleRows<3>(first) *= phi;
      p.template middleCols<3>(first) *= phi;
      p.diagonal().template segment<3>(first).array() += steady_variance * (Scalar(1) - phi * phi);
    } else {
      p.diagonal().template segment<3>(first).array() += k * k * dt_s;
    }
  }
  if constexpr (N > 6) {
    const auto walk = static_cast<Scalar>(config_.temperature_coefficient_walk);
    p.diagonal().template tail<6>().array() += walk * walk * dt_s;
  }
}

template <typename Scalar>
void BiasFilter<Scalar>::predict(Scalar dt_s) {
  if (!(dt_s > Scalar(0))) return;
  if (thermal_) predict_states<12>(xt_, pt_, dt_s);
  else predict_states<6>(x_, p_, dt_s);
}

template <typename Scalar>
template <int N>
BiasUpdate BiasFilter<Scalar>::update_states(Eigen::Matrix<Scalar, N, 1>& x, Eigen::Matrix<Scalar, N, N>& p,
                                             const Eigen::Matrix<Scalar, 3, N>& h, const Vec3& difference) {
  using MatN = Eigen::Matrix<Scalar, N, N>;
  const Vec3 innovation = difference - h * x;
  const Eigen::Matrix<Scalar, N, 3> pht = p * h.transpose();
  Mat3 s = h * pht;
  s.diagonal().array() += measurement_variance_;
  const Eigen::LLT<Mat3> s_llt(s);
  BiasUpdate result;
  result.nis = static_cast<double>(innovation.dot(s_llt.solve(innovation)));

  if (s_llt.info() != Eigen::Success || !(result.nis <= config_.gate_chi2)) {
    ++rejected_;
    if (++consecutive_rejections_ >= config_.max_consecutive_rejections) {
      // A shock steps the biases, not the temperature coefficients: only b is widened.
      const auto widen = static_cast<Scalar>(config_.recovery_sigma * config_.recovery_sigma);
      p.diagonal().template head<6>().array() += widen;
      consecutive_rejections_ = 0;
      ++recoveries_;
      result.recovered = true;
    }
    return result;
  }

  // K = P Hᵀ S⁻¹, then the Joseph form (I−KH)P(I−KH)ᵀ + KRKᵀ keeps P symmetric positive
  // definite under rounding. I−KH is never formed: A = P − K(HP) and A(I−KH)ᵀ = A − (AHᵀ)Kᵀ are
  // products through the 3-wide measurement (3N² multiplications each, not N³).
  const Eigen::Matrix<Scalar, N, 3> gain = s_llt.solve(pht.transpose()).transpose();
  x.noalias() += gain * innovation;
  MatN joseph = p;
  joseph.noalias() -= gain * pht.transpose();  // HP = (PHᵀ)ᵀ, P being symmetric
  const Eigen::Matrix<Scalar, N, 3> aht = joseph * h.transpose();
  joseph.noalias() -= aht * gain.transpose();
  joseph.noalias() += measurement_variance_ * (gain * gain.transpose());
  p = Scalar(0.5) * (joseph + joseph.transpose());

  ++accepted_;
  consecutive_rejections_ = 0;
  result.accepted = true;
  return result;
}

template <typename Scalar>
BiasUpdate BiasFilter<Scalar>::update(const Vec3& difference, const Mat3& r1, const Mat3& r2) {
  if (!thermal_) {
    Eigen::Matrix<Scalar, 3, 6> h;
    h << r1, -r2;
    return update_states<6>(x_, p_, h, difference);
  }
  Eigen::Matrix<Scalar, 3, 12> h;
  h << r1, -r2, r1 * delta_t_[0], -r2 * delta_t_[1];
  return update_states<12>(xt_, pt_, h, difference);
}

template <typename Scalar>
Eigen::Matrix<Scalar, 6, 12> BiasFilter<Scalar>::current_bias_map() const {
  Eigen::Matrix<Scalar, 6, 12> t = Eigen::Matrix<Scalar, 6, 12>::Zero();
  t.template leftCols<6>().setIdentity();
  t.template block<3, 3>(0, 6).diagonal().setConstant(delta_t_[0]);
  t.template block<3, 3>(3, 9).diagonal().setConstant(delta_t_[1]);
  return t;
}

template <typename Scalar>
typename BiasFilter<Scalar>::Vec6 BiasFilter<Scalar>::state() const {
  if (!thermal_) return x_;
  return current_bias_map() * xt_;
}

template <typename Scalar>
typename BiasFilter<Scalar>::Mat6 BiasFilter<Scalar>::covariance() const {
  if (!thermal_) return p_;
  const Eigen::Matrix<Scalar, 6, 12> t = current_bias_map();
  return t * pt_ * t.transpose();
}

template <typename Scalar>
typename BiasFilter<Scalar>::Vec3 BiasFilter<Scalar>::bias(int sensor) const {
  if (!thermal_) return x_.template segment<3>(3 * sensor);
  return xt_.template segment<3>(3 * sensor) +
         xt_.template segment<3>(6 + 3 * sensor) * delta_t_[static_cast<std::size_t>(sensor)];
}

template <typename Scalar>
typename BiasFilter<Scalar>::Vec3 BiasFilter<Scalar>::sigma(int sensor) const {
  if (!thermal_) return p_.diagonal().template segment<3>(3 * sensor).cwiseSqrt();
  // var(b + kΔT) = P_bb + 2ΔT·P_bk + ΔT²·P_kk, per axis.
  const Scalar dt = delta_t_[static_cast<std::size_t>(sensor)];
  const int b = 3 * sensor;
  const int k = 6 + 3 * sensor;
  Vec3 variance;
  for (int axis = 0; axis < 3; ++axis)
    variance(axis) = pt_(b + axis, b + axis) + Scalar(2) * dt * pt_(b + axis, k + axis) + dt * dt * pt_(k + axis, k + axis);
  return variance.cwiseMax(Scalar(0)).cwiseSqrt();
}

template <typename Scalar>
typename BiasFilter<Scalar>::Vec3 BiasFilter<Scalar>::temperature_coefficient(int sensor) const {
  if (!thermal_) return Vec3::Zero();
  return xt_.template segment<3>(6 + 3 * sensor);
}

template <typename Scalar>
typename BiasFilter<Scalar>::Vec3 BiasFilter<Scalar>::temperature_coefficient_sigma(int sensor) const {
  if (!thermal_) return Vec3::Zero();
  return pt_.diagonal().template segment<3>(6 + 3 * sensor).cwiseSqrt();
}

template class BiasFilter<double>;
template class BiasFilter<float>;

}  // namespace driftless::est
