#pragma once
// Small pieces both fits share: rotations as vectors, and dropping windows the model cannot explain.
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bias_knots.hpp"
#include "driftless/calibrate/procedure_data.hpp"

namespace driftless::cal {

Eigen::Matrix3d skew(const Eigen::Vector3d& v);              // skew(v)·x = v × x
Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& rotation_rad);
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& rotation);

// A servo lands a little differently on every move (a hobby servo repeats to ±0.2°), and the
// windows of one dwell share that landing: the fits give each dwell a small rotation φ about the
// servo axis u, so a window's sensor-to-body rotation is R = O·Rot(u, φ)·R_e (O the offset of its
// command from the end's angle, R_e the end's mean rotation). DwellIndex numbers the dwells
// (run, dwell) that occur in a set of windows.
class DwellIndex {
 public:
  explicit DwellIndex(const std::vector<Window>& windows);
  [[nodiscard]] int size() const { return static_cast<int>(index_.size()); }
  [[nodiscard]] int of(const Window& w) const { return index_.at({w.run, w.dwell}); }
  // -1 when the dwell is not in this index.
  [[nodiscard]] int find(std::pair<int, int> run_dwell) const;
  [[nodiscard]] const std::vector<std::pair<int, int>>& keys() const { return keys_; }

 private:
  std::map<std::pair<int, int>, int> index_;
  std::vector<std::pair<int, int>> keys_;
};

// A body-frame vector x in the sensor frame of a landed window, with its derivatives for small
// left-multiplied corrections δ of R_e (body axes) and for the landing φ.
struct LandedVector {
  Eigen::Vector3d sensor;     // R_eᵀ·Rot(u, φ)ᵀ·Oᵀ·x
  Eigen::Matrix3d d_end;      // ∂/∂δ
  Eigen::Vector3d d_landing;  // ∂/∂φ
};
LandedVector landed(const Eigen::Matrix3d& offset, const Eigen::Vector3d& servo_axis, double landing_rad,
                    const Eigen::Matrix3d& end_rotation, const Eigen::Vector3d& x_b);

// Windows whose largest normalised residual component exceeds kOutlierLimit robust sigmas
// (1.4826·MAD of all components, at least 1): a partial turnaround or a knock.
inline constexpr double kOutlierLimit = 5.0;
std::vector<bool> find_outliers(const std::vector<Eigen::Vector3d>& normalized_residuals);

// Servo landings repeat only to a fraction of a degree, so the windows of one dwell share an
// error the per-window weights do not know about. The cluster-robust ("sandwich") covariance
// N⁻¹·(Σ_dwells s·sᵀ + P)·N⁻¹, s the dwell's score Jᵀ·W·r, sees it; the larger of it and the
// model's covariance, element by element on the diagonal, is what the fit reports.
Eigen::MatrixXd sandwich_covariance(const Eigen::MatrixXd& information, const Eigen::MatrixXd& prior_information,
                                    const std::vector<Eigen::VectorXd>& dwell_scores, int prior_offset);
// `model` with its variances raised to `robust`'s where those are larger (correlations kept).
Eigen::MatrixXd larger_covariance(const Eigen::MatrixXd& model, const Eigen::MatrixXd& robust);

// max(1, χ²/dof): the factor that scales the covariance when the data scatter more than modelled.
double variance_factor(double chi2, int dof);

// The time span each recording's windows cover: where its bias knots go.
std::vector<BiasKnots::Span> spans_of(const std::vector<Window>& windows, int runs);

}  // namespace driftless::cal
