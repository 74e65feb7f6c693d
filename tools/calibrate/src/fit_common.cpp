#include "fit_common.hpp"

#include <algorithm>

#include <Eigen/Cholesky>
#include <cmath>

#include <Eigen/Geometry>

#include "driftless/estimator/geometry.hpp"

namespace driftless::cal {

DwellIndex::DwellIndex(const std::vector<Window>& windows) {
  for (const Window& w : windows) {
    if (index_.try_emplace({w.run, w.dwell}, static_cast<int>(keys_.size())).second) keys_.emplace_back(w.run, w.dwell);
  }
}

int DwellIndex::find(std::pair<int, int> run_dwell) const {
  const auto it = index_.find(run_dwell);
  return it == index_.end() ? -1 : it->second;
}

LandedVector landed(const Eigen::Matrix3d& offset, const Eigen::Vector3d& servo_axis, double landing_rad,
                    const Eigen::Matrix3d& end_rotation, const Eigen::Vector3d& x_b) {
  // R_eᵀ·exp(−δ×)·q ≈ R_eᵀ·(q − δ×q), and Rot(u, φ + dφ)ᵀ·y ≈ Rot(u, φ)ᵀ·(y − dφ·u×y), whose
  // derivative is the δ one along u (Rot(u, φ) keeps u).
  const Eigen::Vector3d q = (offset * est::rotation_about<double>(servo_axis, landing_rad)).transpose() * x_b;
  LandedVector v;
  v.sensor = end_rotation.transpose() * q;
  v.d_end = end_rotation.transpose() * skew(q);
  v.d_landing = v.d_end * servo_axis;
  return v;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& rotation_rad) {
  const double angle = rotation_rad.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation_rad / angle).toRotationMatrix();
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

std::vector<bool> find_outliers(const std::vector<Eigen::Vector3d>& normalized_residuals) {
  std::vector<double> magnitudes;
  for (const Eigen::Vector3d& r : normalized_residuals)
    for (int axis = 0; axis < 3; ++axis) magnitudes.push_back(std::abs(r(axis)));
  std::vector<bool> out(normalized_residuals.size(), false);
  if (magnitudes.empty()) return out;
  auto mid = magnitudes.begin() + static_cast<std::ptrdiff_t>(magnitudes.size() / 2);
  std::nth_element(magnitudes.begin(), mid, magnitudes.end());
  const double scale = std::max(1.0, 1.4826 * *mid);
  for (std::size_t w = 0; w < normalized_residuals.size(); ++w) {
    out[w] = normalized_residuals[w].cwiseAbs().maxCoeff() > kOutlierLimit * scale;
  }
  return out;
}

Eigen::MatrixXd sandwich_covariance(const Eigen::MatrixXd& information, const Eigen::MatrixXd& prior_information,
                                    const std::vector<Eigen::VectorXd>& dwell_scores, int prior_offset) {
  const auto n = information.rows();
  Eigen::MatrixXd meat = Eigen::MatrixXd::Zero(n, n);
  for (const Eigen::VectorXd& s : dwell_scores) meat.noalias() += s * s.transpose();
  meat.bottomRightCorner(n - prior_offset, n - prior_offset) += prior_information;
  const auto solver = information.ldlt();
  const Eigen::MatrixXd left = solver.solve(meat);
  return solver.solve(left.transpose()).transpose();
}

Eigen::MatrixXd larger_covariance(const Eigen::MatrixXd& model, const Eigen::MatrixXd& robust) {
  const Eigen::VectorXd model_sd = model.diagonal().cwiseSqrt();
  Eigen::VectorXd scale(model.rows());
  for (Eigen::Index k = 0; k < model.rows(); ++k) {
    scale(k) = model_sd(k) > 0.0 ? std::max(1.0, std::sqrt(std::max(0.0, robust(k, k))) / model_sd(k)) : 1.0;
  }
  return scale.asDiagonal() * model * scale.asDiagonal();
}

double variance_factor(double chi2, int dof) { return dof > 0 ? std::max(1.0, chi2 / dof) : 1.0; }

std::vector<BiasKnots::Span> spans_of(const std::vector<Window>& windows, int runs) {
  std::vector<BiasKnots::Span> spans(static_cast<std::size_t>(runs), {0.0, 0.0});
  std::vector<bool> seen(static_cast<std::size_t>(runs), false);
  for (const Window& w : windows) {
    auto& s = spans[static_cast<std::size_t>(w.run)];
    if (!seen[static_cast<std::size_t>(w.run)]) s = {w.t_s, w.t_s};
    seen[static_cast<std::size_t>(w.run)] = true;
    s.start_s = std::min(s.start_s, w.t_s);
    s.end_s = std::max(s.end_s, w.t_s);
  }
  return spans;
}

}  // namespace driftless::cal
