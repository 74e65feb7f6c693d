#include "driftless/estimator/fixed_bias_filter.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace driftless::est {
namespace {

// h·P·hᵀ from hu = h·U, coefficient by coefficient. Written as a plain product, 3×14 by 14×3 is
// large enough for Eigen to take its blocked matrix-product kernel, which cost the 14-state filter
// some 1 700 instructions a sample on a Cortex-M4F.
template <typename Scalar, int N>
Mat3T<Scalar> innovation_covariance(const Eigen::Matrix<Scalar, 3, N>& hu, const Eigen::Matrix<Scalar, N, 1>& d) {
  return (hu * d.asDiagonal()).lazyProduct(hu.transpose());
}

}  // namespace

template <typename Scalar, bool T, bool L>
FixedBiasFilter<Scalar, T, L>::FixedBiasFilter(const BiasFilterConfig& config, Scalar measurement_variance,
                                               std::array<Scalar, kSensorCount> landing_variance)
    : config_(config), measurement_variance_(measurement_variance), landing_variance_(landing_variance) {
  reset();
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::reset() {
  const auto bias_variance = static_cast<Scalar>(config_.initial_sigma * config_.initial_sigma);
  x_.setZero();
  State variance = State::Zero();
  variance.template segment<6>(kBiasOffset).setConstant(bias_variance);
  if constexpr (T) {
    variance.template segment<6>(kCoefficientOffset).setConstant(
        static_cast<Scalar>(config_.temperature_coefficient_sigma * config_.temperature_coefficient_sigma));
  }
  if constexpr (L) {
    for (int i = 0; i < kSensorCount; ++i) variance(landing_offset(i)) = landing_variance_[static_cast<std::size_t>(i)];
  }
  p_.set_diagonal(variance);
  pending_bias_dt_s_ = Scalar(0);
  // A new reference with the coefficients forgotten: b alone is the bias at the next reading.
  have_reference_ = {false, false};
  delta_t_ = {Scalar(0), Scalar(0)};
  consecutive_rejections_ = 0;
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::observe_temperature(int sensor, Scalar temp_c) {
  if constexpr (!T) {
    static_cast<void>(sensor);
    static_cast<void>(temp_c);
  } else {
    if (!std::isfinite(temp_c)) return;
    const auto k = static_cast<std::size_t>(sensor);
    if (!have_reference_[k]) {
      reference_c_[k] = temp_c;
      have_reference_[k] = true;
    }
    const Scalar moved = temp_c - reference_c_[k];
    const auto deadband = static_cast<Scalar>(config_.temperature_deadband_c);
    delta_t_[k] = moved - std::clamp(moved, -deadband, deadband);
  }
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::predict(Scalar dt_s) {
  if (!(dt_s > Scalar(0))) return;
  if constexpr (T) {
    const auto walk = static_cast<Scalar>(config_.temperature_coefficient_walk);
    for (int i = kCoefficientOffset; i < kCoefficientOffset + 6; ++i) p_.add_variance(i, walk * walk * dt_s);
  }
  pending_bias_dt_s_ += dt_s;
  if (pending_bias_dt_s_ >= static_cast<Scalar>(kBiasWalkInterval_s)) propagate_biases();
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::propagate_biases() {
  const Scalar dt_s = pending_bias_dt_s_;
  pending_bias_dt_s_ = Scalar(0);
  for (int sensor = 0; sensor < kSensorCount; ++sensor) {
    const auto k = static_cast<Scalar>(config_.bias_random_walk[static_cast<std::size_t>(sensor)]);
    const int first = bias_offset(sensor);
    if (config_.bias_correlation_time_s > 0.0) {
      const auto tau = static_cast<Scalar>(config_.bias_correlation_time_s);
      const Scalar phi = std::exp(-dt_s / tau);
      // 1 − φ² as −expm1(−2·dt/τ): in float, φ rounds to 1 for τ beyond a few hours at 1 kHz.
      const Scalar added = k * k * tau / Scalar(2) * -std::expm1(Scalar(-2) * dt_s / tau);
      x_.template segment<3>(first) *= phi;
      for (int i = first; i < first + 3; ++i) {
        // Below this the bias has forgotten its past: the factor's 1/φ would only overflow.
        constexpr Scalar kSmallestDecay = Scalar(1e-6);
        if (phi >= kSmallestDecay) {
          p_.scale(i, phi);
          p_.add_variance(i, added);
        } else {
          x_(i) = Scalar(0);
          p_.renew(i, added);
        }
      }
    } else {
      for (int i = first; i < first + 3; ++i) p_.add_variance(i, k * k * dt_s);
    }
  }
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::renew_landing(int sensor) {
  if constexpr (L) {
    const int i = landing_offset(sensor);
    x_(i) = Scalar(0);
    p_.renew(i, landing_variance_[static_cast<std::size_t>(sensor)]);
  } else {
    static_cast<void>(sensor);
  }
}

template <typename Scalar, bool T, bool L>
BiasUpdateT<Scalar> FixedBiasFilter<Scalar, T, L>::update(const Vec3& difference, const Mat3& r1, const Mat3& r2,
                                                 const LandingColumns& landing_columns) {
  Jacobian h;
  h.template block<3, 3>(0, bias_offset(0)) = r1;
  h.template block<3, 3>(0, bias_offset(1)) = -r2;
  if constexpr (T) {
    h.template block<3, 3>(0, coefficient_offset(0)) = r1 * delta_t_[0];
    h.template block<3, 3>(0, coefficient_offset(1)) = -r2 * delta_t_[1];
  }
  if constexpr (L) {
    h.template rightCols<kSensorCount>() = landing_columns;
  } else {
    static_cast<void>(landing_columns);
  }
  // The de-rotation already used δ̂, so the landing states predict no difference of their own.
  const Vec3 innovation =
      difference - h.template leftCols<kLandingOffset>() * x_.template head<kLandingOffset>();
  const Jacobian hu = p_.times_u(h);
  Mat3 s = innovation_covariance(hu, p_.d());
  s.diagonal().array() += measurement_variance_;
  const Eigen::LLT<Mat3> s_llt(s);
  BiasUpdateT<Scalar> result;
  result.nis = innovation.dot(s_llt.solve(innovation));
  result.innovation = innovation;
  if (s_llt.info() == Eigen::Success) {
    result.whitened = s_llt.matrixL().solve(innovation);
  } else {
    result.whitened.setConstant(std::numeric_limits<Scalar>::quiet_NaN());
  }

  // In double as configured, so that the float build gates exactly where the double one would.
  if (s_llt.info() != Eigen::Success || !(static_cast<double>(result.nis) <= config_.gate_chi2)) {
    ++rejected_;
    if (++consecutive_rejections_ >= config_.max_consecutive_rejections) {
      widen_biases(static_cast<Scalar>(config_.recovery_sigma));
      result.recovered = true;
    }
    return result;
  }

  apply_axes(h, hu, innovation, measurement_variance_);

  ++accepted_;
  consecutive_rejections_ = 0;
  result.accepted = true;
  return result;
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::apply_axes(const Jacobian& h, const Jacobian& hu, const Vec3& innovation, Scalar variance) {
  // With independent noise per axis, three scalar updates in turn are the vector update; each
  // axis's innovation is taken against the state the axes before it have moved. The first axis
  // finds U as the gate saw it, so its h·U is the gate's.
  State change = State::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    const Scalar remaining = innovation(axis) - (h.row(axis) * change).value();
    Scalar innovation_variance = Scalar(0);
    const State gain = axis == 0 ? p_.update_projected(hu.row(0), variance, innovation_variance)
                                 : p_.update(h.row(axis), variance, innovation_variance);
    change += gain * remaining;
  }
  x_ += change;
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::widen_biases(Scalar sigma) {
  for (int i = kBiasOffset; i < kBiasOffset + 6; ++i) p_.add_variance(i, sigma * sigma);
  consecutive_rejections_ = 0;
  ++recoveries_;
}

template <typename Scalar, bool T, bool L>
void FixedBiasFilter<Scalar, T, L>::observe_landing(const Vec3& residual, const LandingColumns& columns, const Mat3& noise) {
  if constexpr (L) {
    // Whitened by the noise's Cholesky factor L (residual and rows times L⁻¹), the noise is I and
    // the axes can go in one after another; the gate's residualᵀS⁻¹residual is unchanged by it.
    const Eigen::LLT<Mat3> noise_llt(noise);
    if (noise_llt.info() != Eigen::Success) return;
    // Only the landing columns are not zero; L⁻¹ of the rest is zero.
    Jacobian h_white = Jacobian::Zero();
    h_white.template rightCols<kSensorCount>() = noise_llt.matrixL().solve(columns);
    const Vec3 residual_white = noise_llt.matrixL().solve(residual);
    const Jacobian hu = p_.times_u(h_white);
    Mat3 s = innovation_covariance(hu, p_.d());
    s.diagonal().array() += Scalar(1);
    const Eigen::LLT<Mat3> s_llt(s);
    if (s_llt.info() != Eigen::Success) return;
    if (!(residual_white.dot(s_llt.solve(residual_white)) <= config_.gate_chi2)) return;
    apply_axes(h_white, hu, residual_white, Scalar(1));
  } else {
    static_cast<void>(residual);
    static_cast<void>(columns);
    static_cast<void>(noise);
  }
}

template <typename Scalar, bool T, bool L>
typename FixedBiasFilter<Scalar, T, L>::BiasMap FixedBiasFilter<Scalar, T, L>::current_bias_map() const
  requires T
{
  BiasMap t = BiasMap::Zero();
  t.template block<6, 6>(0, kBiasOffset).setIdentity();
  t.template block<3, 3>(0, coefficient_offset(0)).diagonal().setConstant(delta_t_[0]);
  t.template block<3, 3>(3, coefficient_offset(1)).diagonal().setConstant(delta_t_[1]);
  return t;
}

template <typename Scalar, bool T, bool L>
typename FixedBiasFilter<Scalar, T, L>::Vec6 FixedBiasFilter<Scalar, T, L>::state() const {
  if constexpr (T) return current_bias_map() * x_;
  else return x_.template segment<6>(kBiasOffset);
}

template <typename Scalar, bool T, bool L>
typename FixedBiasFilter<Scalar, T, L>::Mat6 FixedBiasFilter<Scalar, T, L>::covariance() const {
  if constexpr (T) {
    return p_.projected(current_bias_map());
  } else {
    BiasMap t = BiasMap::Zero();
    t.template block<6, 6>(0, kBiasOffset).setIdentity();
    return p_.projected(t);
  }
}

template <typename Scalar, bool T, bool L>
typename FixedBiasFilter<Scalar, T, L>::Vec3 FixedBiasFilter<Scalar, T, L>::bias(int sensor) const {
  if constexpr (T) {
    return x_.template segment<3>(bias_offset(sensor)) +
           x_.template segment<3>(coefficient_offset(sensor)) * delta_t_[static_cast<std::size_t>(sensor)];
  } else {
    return x_.template segment<3>(bias_offset(sensor));
  }
}

template <typename Scalar, bool T, bool L>
typename FixedBiasFilter<Scalar, T, L>::Vec3 FixedBiasFilter<Scalar, T, L>::sigma(int sensor) const {
  const int b = bias_offset(sensor);
  if constexpr (T) {
    // var(b + kΔT) per axis: (e_b + ΔT·e_k)·U, squared and weighted by D, is two rows of U.
    const Scalar dt = delta_t_[static_cast<std::size_t>(sensor)];
    const int k = coefficient_offset(sensor);
    Vec3 variance;
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Matrix<Scalar, 1, kStates> row = p_.u().row(b + axis) + dt * p_.u().row(k + axis);
      variance(axis) = (row.array().square() * p_.d().transpose().array()).sum();
    }
    return variance.cwiseSqrt();
  } else {
    Vec3 variance;
    for (int axis = 0; axis < 3; ++axis) variance(axis) = p_.variance(b + axis);
    return variance.cwiseSqrt();
  }
}

template <typename Scalar, bool T, bool L>
typename FixedBiasFilter<Scalar, T, L>::Vec3 FixedBiasFilter<Scalar, T, L>::temperature_coefficient(int sensor) const {
  if constexpr (T) {
    return x_.template segment<3>(coefficient_offset(sensor));
  } else {
    static_cast<void>(sensor);
    return Vec3::Zero();
  }
}

template <typename Scalar, bool T, bool L>
typename FixedBiasFilter<Scalar, T, L>::Vec3 FixedBiasFilter<Scalar, T, L>::temperature_coefficient_sigma(int sensor) const {
  if constexpr (T) {
    const int k = coefficient_offset(sensor);
    return Vec3(p_.variance(k), p_.variance(k + 1), p_.variance(k + 2)).cwiseSqrt();
  } else {
    static_cast<void>(sensor);
    return Vec3::Zero();
  }
}

template <typename Scalar, bool T, bool L>
Scalar FixedBiasFilter<Scalar, T, L>::landing_angle(int sensor) const {
  if constexpr (L) return x_(landing_offset(sensor));
  static_cast<void>(sensor);
  return Scalar(0);
}

template <typename Scalar, bool T, bool L>
Scalar FixedBiasFilter<Scalar, T, L>::landing_sigma(int sensor) const {
  if constexpr (L) return std::sqrt(p_.variance(landing_offset(sensor)));
  static_cast<void>(sensor);
  return Scalar(0);
}

template class FixedBiasFilter<double, false, false>;
template class FixedBiasFilter<double, true, false>;
template class FixedBiasFilter<double, false, true>;
template class FixedBiasFilter<double, true, true>;
template class FixedBiasFilter<float, false, false>;
template class FixedBiasFilter<float, true, false>;
template class FixedBiasFilter<float, false, true>;
template class FixedBiasFilter<float, true, true>;

}  // namespace driftless::est
