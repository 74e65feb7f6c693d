#include "gyro_fit.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>

#include "bias_knots.hpp"
#include "fit_common.hpp"

namespace driftless::cal {
namespace {

constexpr int kMatrixParameters = 18;  // C_g and G, row-major
constexpr int kEndOffset = kMatrixParameters;
constexpr int kLandingOffset = kEndOffset + 6;
constexpr int kMaxIterations = 20;

Eigen::Matrix3d row_major(const Eigen::VectorXd& x, int offset) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = x(offset + 3 * r + c);
  return m;
}

struct Regressors {
  Eigen::Vector3d omega_b;  // true rate in B, before the window's offset rotation
  Eigen::Vector3d force_b;
};

Regressors regressors(const SensorFitSetup& setup, const Window& w) {
  const Eigen::Vector3d up = up_in_body(w.orientation);
  Regressors r;
  r.omega_b = earth_rate_in_body(w.orientation, setup.latitude_rad, w.table_angle_rad) + w.table_rate_radps * up;
  r.force_b = setup.gravity_mps2 * up;
  return r;
}

// The accelerometer fit's result as a prior on [δ−, δ+, landings] of these windows' dwells:
// its covariance marginalised to the dwells present, inverted; dwells the accelerometer never
// saw (inside swings) get the landings' spread.
struct RotationPrior {
  Eigen::VectorXd mean;
  Eigen::MatrixXd information;
};

RotationPrior rotation_prior(const AccelFit& accel, const DwellIndex& dwells) {
  const int landings = dwells.size();
  std::vector<int> from_accel;  // rows of accel.rotation_covariance, for the ends and the shared dwells
  std::vector<int> to_gyro;
  for (int k = 0; k < 6; ++k) {
    from_accel.push_back(k);
    to_gyro.push_back(k);
  }
  RotationPrior p;
  p.mean = Eigen::VectorXd::Zero(6 + landings);
  p.information = Eigen::MatrixXd::Zero(6 + landings, 6 + landings);
  for (int d = 0; d < landings; ++d) {
    const auto it = std::find(accel.landing_dwells.begin(), accel.landing_dwells.end(), dwells.keys()[static_cast<std::size_t>(d)]);
    if (it == accel.landing_dwells.end()) {
      p.information(6 + d, 6 + d) = 1.0 / (accel.landing_sigma_rad * accel.landing_sigma_rad);
      continue;
    }
    const auto a = static_cast<int>(it - accel.landing_dwells.begin());
    p.mean(6 + d) = accel.landing_rad(a);
    from_accel.push_back(6 + a);
    to_gyro.push_back(6 + d);
  }
  const auto m = static_cast<Eigen::Index>(from_accel.size());
  const Eigen::MatrixXd marginal = accel.rotation_covariance(from_accel, from_accel);
  const Eigen::MatrixXd information = marginal.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
  p.information(to_gyro, to_gyro) = information;
  return p;
}

}  // namespace

GyroFit fit_gyro(const SensorFitSetup& setup, const AccelFit& accel, const std::vector<Window>& windows_in,
                 double noise_density, double bias_random_walk, double initial_sigma) {
  std::vector<Window> windows = windows_in;
  const double sigma = noise_density / std::sqrt(setup.window_s);
  const double weight = 1.0 / (sigma * sigma);
  GyroFit fit;
  for (int round = 0; round < 3; ++round) {
    const BiasKnots knots(spans_of(windows, setup.runs), setup.knot_spacing_s);
    const DwellIndex dwells(windows);
    const int landings = dwells.size();
    const int bias_offset = kLandingOffset + landings;
    const int n = bias_offset + knots.parameter_count();
    const RotationPrior rotations = rotation_prior(accel, dwells);
    Eigen::MatrixXd prior = Eigen::MatrixXd::Zero(n - kEndOffset, n - kEndOffset);
    prior.topLeftCorner(6 + landings, 6 + landings) = rotations.information;
    prior.bottomRightCorner(knots.parameter_count(), knots.parameter_count()) =
        knots.prior_information(bias_random_walk, initial_sigma);

    // Gauss–Newton: linear in C_g, G and the bias, nearly so in the small rotations.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    x.segment(kLandingOffset, landings) = rotations.mean.tail(landings);
    for (int r = 0; r < 3; ++r) x(4 * r) = 1.0;  // C_g = I
    std::array<Eigen::Matrix3d, 2> ends = accel.end_rotation;
    Eigen::MatrixXd info(n, n);
    std::vector<Eigen::Vector3d> residuals(windows.size());
    std::vector<Eigen::VectorXd> scores;
    double chi2 = 0.0;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
      Eigen::VectorXd z = x.tail(n - kEndOffset);
      for (int e = 0; e < 2; ++e) z.segment<3>(3 * e) = rotation_log(ends[e] * accel.end_rotation[e].transpose());
      z.head(6 + landings) -= rotations.mean;
      info.setZero();
      info.bottomRightCorner(n - kEndOffset, n - kEndOffset) = prior;
      Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
      gradient.tail(n - kEndOffset) = -prior * z;
      chi2 = z.dot(prior * z);
      scores.assign(static_cast<std::size_t>(landings), Eigen::VectorXd::Zero(n));
      const Eigen::Matrix3d c_g = row_major(x, 0);
      const Eigen::Matrix3d g_s = row_major(x, 9);
      for (std::size_t k = 0; k < windows.size(); ++k) {
        const Window& w = windows[k];
        const int d = dwells.of(w);
        const Regressors r = regressors(setup, w);
        const Eigen::Matrix3d offset = offset_from_end(setup, w);
        const double landing = x(kLandingOffset + d);
        const LandedVector omega = landed(offset, setup.servo_axis, landing, ends[w.end], r.omega_b);
        const LandedVector force = landed(offset, setup.servo_axis, landing, ends[w.end], r.force_b);
        const BiasKnots::Weights b = knots.at(w.run, w.t_s);
        Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, n);
        for (int row = 0; row < 3; ++row) {
          j.block<1, 3>(row, 3 * row) = omega.sensor.transpose();
          j.block<1, 3>(row, 9 + 3 * row) = force.sensor.transpose();
        }
        j.block<3, 3>(0, kEndOffset + 3 * w.end) = c_g * omega.d_end + g_s * force.d_end;
        j.col(kLandingOffset + d) = c_g * omega.d_landing + g_s * force.d_landing;
        j.block<3, 3>(0, bias_offset + 3 * b.knot0) += b.weight0 * Eigen::Matrix3d::Identity();
        j.block<3, 3>(0, bias_offset + 3 * b.knot1) += b.weight1 * Eigen::Matrix3d::Identity();
        const Eigen::Vector3d predicted = c_g * omega.sensor + g_s * force.sensor + b.weight0 * x.segment<3>(bias_offset + 3 * b.knot0) +
                                          b.weight1 * x.segment<3>(bias_offset + 3 * b.knot1);
        residuals[k] = w.gyro_radps - predicted;
        info.noalias() += weight * j.transpose() * j;
        const Eigen::VectorXd score = weight * j.transpose() * residuals[k];
        gradient += score;
        scores[static_cast<std::size_t>(d)] += score;
        chi2 += weight * residuals[k].squaredNorm();
      }
      const Eigen::VectorXd step = info.ldlt().solve(gradient);
      x.head(kEndOffset) += step.head(kEndOffset);
      for (int e = 0; e < 2; ++e) ends[e] = rotation_exp(step.segment<3>(kEndOffset + 3 * e)) * ends[e];
      x.tail(n - kLandingOffset) += step.tail(n - kLandingOffset);
      if (step.head(bias_offset).cwiseAbs().maxCoeff() < 1e-13) break;
    }

    std::vector<Eigen::Vector3d> normalized(windows.size());
    for (std::size_t k = 0; k < windows.size(); ++k) normalized[k] = residuals[k] / sigma;
    const std::vector<bool> outlier = find_outliers(normalized);
    const auto rejected = static_cast<int>(std::count(outlier.begin(), outlier.end(), true));
    if (rejected > 0 && round < 2) {
      std::vector<Window> kept;
      for (std::size_t k = 0; k < windows.size(); ++k)
        if (!outlier[k]) kept.push_back(windows[k]);
      fit.rejected += rejected;
      windows = std::move(kept);
      continue;
    }

    const int dof = 3 * static_cast<int>(windows.size()) - kMatrixParameters;
    fit.variance_factor = variance_factor(chi2, dof);
    const Eigen::MatrixXd covariance = larger_covariance(info.ldlt().solve(Eigen::MatrixXd::Identity(n, n)) * fit.variance_factor,
                                                         sandwich_covariance(info, prior, scores, kEndOffset));
    const Eigen::VectorXd sd = covariance.diagonal().cwiseSqrt();
    fit.scale_misalignment = row_major(x, 0);
    fit.g_sensitivity = row_major(x, 9);
    fit.scale_sigma = row_major(sd, 0);
    fit.g_sensitivity_sigma = row_major(sd, 9);
    fit.end_rotation = ends;
    fit.end_covariance = covariance.block<6, 6>(kEndOffset, kEndOffset);
    double rest_sum = 0.0, swing_sum = 0.0;
    for (std::size_t k = 0; k < windows.size(); ++k) {
      if (windows[k].kind == WindowKind::rest) {
        rest_sum += residuals[k].squaredNorm();
        ++fit.rest_windows;
      } else {
        swing_sum += residuals[k].squaredNorm();
        ++fit.swing_windows;
      }
    }
    fit.rest_rms_radps = std::sqrt(rest_sum / (3.0 * std::max(1, fit.rest_windows)));
    fit.swing_rms_radps = std::sqrt(swing_sum / (3.0 * std::max(1, fit.swing_windows)));
    break;
  }
  return fit;
}

}  // namespace driftless::cal
