#include "accel_fit.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "bias_knots.hpp"
#include "driftless/estimator/geometry.hpp"
#include "fit_common.hpp"

namespace driftless::cal {
namespace {

constexpr int kScaleParameters = 6;  // symmetric C: c00 c11 c22 c01 c02 c12
constexpr int kEndOffset = kScaleParameters;
constexpr int kLandingOffset = kEndOffset + 6;
constexpr int kMaxIterations = 30;
constexpr int kMaxSpreadUpdates = 10;
constexpr double kSpreadTolerance = 0.02;
constexpr double kMinLandingSigma_rad = 1e-5;  // a servo that repeats perfectly still gets a finite prior

Eigen::Matrix3d symmetric(const Eigen::Matrix<double, 6, 1>& c) {
  Eigen::Matrix3d m;
  m << c(0), c(3), c(4), c(3), c(1), c(5), c(4), c(5), c(2);
  return m;
}

// ∂(C·v)/∂c for the symmetric parameterisation.
Eigen::Matrix<double, 3, 6> scale_jacobian(const Eigen::Vector3d& v) {
  Eigen::Matrix<double, 3, 6> j = Eigen::Matrix<double, 3, 6>::Zero();
  j(0, 0) = v(0);
  j(1, 1) = v(1);
  j(2, 2) = v(2);
  j(0, 3) = v(1); j(1, 3) = v(0);
  j(0, 4) = v(2); j(2, 4) = v(0);
  j(1, 5) = v(2); j(2, 5) = v(1);
  return j;
}

}  // namespace

Eigen::Matrix3d offset_from_end(const SensorFitSetup& setup, const Window& w) {
  return est::rotation_about<double>(setup.servo_axis, w.command_rad - setup.end_angle_rad[w.end]);
}

namespace {

struct Solution {
  Eigen::Matrix<double, 6, 1> c = (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 0, 0, 0).finished();
  std::array<Eigen::Matrix3d, 2> ends{};
  Eigen::VectorXd landing;
  Eigen::VectorXd bias;
};

struct Linearized {
  Eigen::MatrixXd information;
  Eigen::MatrixXd prior;  // from kEndOffset on: none on the ends, the landings' and the bias chain's
  std::vector<Eigen::Vector3d> residuals;
  std::vector<Eigen::VectorXd> dwell_scores;
  double chi2 = 0.0;
};

// Gauss–Newton from `x` to convergence, the landings with prior N(0, landing_sigma²).
Linearized solve(const SensorFitSetup& setup, const std::vector<Window>& rest, const DwellIndex& dwells,
                 const BiasKnots& knots, const Eigen::MatrixXd& bias_prior, double sigma, double landing_sigma,
                 Solution& x) {
  const int landings = dwells.size();
  const int bias_offset = kLandingOffset + landings;
  const int n = bias_offset + knots.parameter_count();
  Linearized lin;
  lin.prior = Eigen::MatrixXd::Zero(n - kEndOffset, n - kEndOffset);
  lin.prior.block(6, 6, landings, landings).diagonal().setConstant(1.0 / (landing_sigma * landing_sigma));
  lin.prior.bottomRightCorner(knots.parameter_count(), knots.parameter_count()) = bias_prior;
  lin.residuals.resize(rest.size());
  const double weight = 1.0 / (sigma * sigma);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    Eigen::VectorXd z(n - kEndOffset);
    z << Eigen::VectorXd::Zero(6), x.landing, x.bias;
    lin.information = Eigen::MatrixXd::Zero(n, n);
    lin.information.bottomRightCorner(n - kEndOffset, n - kEndOffset) = lin.prior;
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
    gradient.tail(n - kEndOffset) = -lin.prior * z;
    lin.chi2 = z.dot(lin.prior * z);
    std::vector<Eigen::VectorXd> scores(static_cast<std::size_t>(landings), Eigen::VectorXd::Zero(n));
    const Eigen::Matrix3d c_matrix = symmetric(x.c);
    for (std::size_t k = 0; k < rest.size(); ++k) {
      const Window& w = rest[k];
      const int d = dwells.of(w);
      const LandedVector f = landed(offset_from_end(setup, w), setup.servo_axis, x.landing(d), x.ends[w.end],
                                    setup.gravity_mps2 * up_in_body(w.orientation));
      const BiasKnots::Weights b = knots.at(w.run, w.t_s);
      const Eigen::Vector3d predicted =
          c_matrix * f.sensor + b.weight0 * x.bias.segment<3>(3 * b.knot0) + b.weight1 * x.bias.segment<3>(3 * b.knot1);
      lin.residuals[k] = w.accel_mps2 - predicted;
      Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, n);
      j.leftCols<kScaleParameters>() = scale_jacobian(f.sensor);
      j.block<3, 3>(0, kEndOffset + 3 * w.end) = c_matrix * f.d_end;
      j.col(kLandingOffset + d) = c_matrix * f.d_landing;
      j.block<3, 3>(0, bias_offset + 3 * b.knot0) += b.weight0 * Eigen::Matrix3d::Identity();
      j.block<3, 3>(0, bias_offset + 3 * b.knot1) += b.weight1 * Eigen::Matrix3d::Identity();
      lin.information.noalias() += weight * j.transpose() * j;
      const Eigen::VectorXd score = weight * j.transpose() * lin.residuals[k];
      gradient += score;
      scores[static_cast<std::size_t>(d)] += score;
      lin.chi2 += weight * lin.residuals[k].squaredNorm();
    }
    lin.dwell_scores = std::move(scores);
    const Eigen::VectorXd step = lin.information.ldlt().solve(gradient);
    x.c += step.head<kScaleParameters>();
    for (int e = 0; e < 2; ++e) x.ends[e] = rotation_exp(step.segment<3>(kEndOffset + 3 * e)) * x.ends[e];
    x.landing += step.segment(kLandingOffset, landings);
    x.bias += step.tail(knots.parameter_count());
    if (step.head(bias_offset).cwiseAbs().maxCoeff() < 1e-13) break;
  }
  return lin;
}

}  // namespace

AccelFit fit_accelerometer(const SensorFitSetup& setup, const std::vector<Window>& rest_in, double noise_density,
                           double bias_random_walk, double initial_sigma) {
  std::vector<Window> rest = rest_in;
  const double sigma = noise_density / std::sqrt(setup.window_s);
  AccelFit fit;
  for (int round = 0; round < 3; ++round) {
    const BiasKnots knots(spans_of(rest, setup.runs), setup.knot_spacing_s);
    const DwellIndex dwells(rest);
    const int landings = dwells.size();
    const int n = kLandingOffset + landings + knots.parameter_count();
    const Eigen::MatrixXd bias_prior = knots.prior_information(bias_random_walk, initial_sigma);
    Solution x;
    x.ends = setup.nominal_end;
    x.landing = Eigen::VectorXd::Zero(landings);
    x.bias = Eigen::VectorXd::Zero(knots.parameter_count());
    // EM on the landings' variance: σ² ← mean of (φ̂² + var φ̂) until it settles.
    double spread = std::max(kMinLandingSigma_rad, setup.landing_sigma_rad);
    Linearized lin;
    Eigen::MatrixXd model_covariance;
    for (int update = 0; update < kMaxSpreadUpdates; ++update) {
      lin = solve(setup, rest, dwells, knots, bias_prior, sigma, spread, x);
      model_covariance = lin.information.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
      if (landings == 0) break;
      const double mean_square =
          (x.landing.squaredNorm() + model_covariance.diagonal().segment(kLandingOffset, landings).sum()) / landings;
      const double next = std::max(kMinLandingSigma_rad, std::sqrt(mean_square));
      const bool settled = std::abs(next / spread - 1.0) < kSpreadTolerance;
      spread = next;
      if (settled) break;
    }
    std::vector<Eigen::Vector3d> normalized(lin.residuals.size());
    for (std::size_t k = 0; k < lin.residuals.size(); ++k) normalized[k] = lin.residuals[k] / sigma;
    const std::vector<bool> outlier = find_outliers(normalized);
    const auto rejected = static_cast<int>(std::count(outlier.begin(), outlier.end(), true));
    if (rejected > 0 && round < 2) {
      std::vector<Window> kept;
      for (std::size_t k = 0; k < rest.size(); ++k)
        if (!outlier[k]) kept.push_back(rest[k]);
      fit.rejected += rejected;
      rest = std::move(kept);
      continue;
    }
    const int dof = 3 * static_cast<int>(rest.size()) - kLandingOffset;
    fit.variance_factor = variance_factor(lin.chi2, dof);
    const Eigen::MatrixXd covariance = larger_covariance(
        model_covariance * fit.variance_factor, sandwich_covariance(lin.information, lin.prior, lin.dwell_scores, kEndOffset));
    fit.scale_misalignment = symmetric(x.c);
    fit.end_rotation = x.ends;
    fit.end_covariance = covariance.block<6, 6>(kEndOffset, kEndOffset);
    fit.landing_dwells = dwells.keys();
    fit.landing_rad = x.landing;
    fit.rotation_covariance = covariance.block(kEndOffset, kEndOffset, 6 + landings, 6 + landings);
    fit.landing_sigma_rad = spread;
    const Eigen::Matrix<double, 6, 1> c_sigma = covariance.topLeftCorner<6, 6>().diagonal().cwiseSqrt();
    fit.scale_sigma = symmetric(c_sigma);
    double sum = 0.0;
    for (const Eigen::Vector3d& r : lin.residuals) sum += r.squaredNorm();
    fit.rest_rms_mps2 = std::sqrt(sum / (3.0 * static_cast<double>(std::max<std::size_t>(1, lin.residuals.size()))));
    fit.windows = static_cast<int>(rest.size());
    break;
  }
  return fit;
}

}  // namespace driftless::cal
