#pragma once
// A covariance held as P = U·D·Uᵀ (U unit upper triangular, D diagonal, both fixed-size), and the
// operations a Kalman filter needs on it, each keeping D ≥ 0 by construction: Bierman's scalar
// measurement update and the Agee–Turner rank-one update (G. J. Bierman, "Factorization Methods
// for Discrete Sequential Estimation", 1977, ch. V and VI; C. L. Thornton and G. J. Bierman,
// "UDUᵀ covariance factorization for Kalman filtering", 1980).
//
// Why not P itself: a bias filter's P spans more than the single-precision range of resolution.
// At start-up the biases are uncertain to 0.35 rad/s each while their difference is soon known to
// 1e-4 rad/s, so P's eigenvalues are 1e-1 and 1e-8 and the rounding of a float update (6e-8 of
// the largest) turns the small one negative; the filter then rejects every sample (docs/mcu.md,
// "The float filter diverged in flight"). The factors carry the same information with the small
// eigenvalue in D, never as the difference of two large numbers.
//
// Costs for n states: a scalar update about 1.5n² multiply-adds; adding variance to state i about
// i²/2, so the states that receive process noise on every sample belong at the front.
#include <Eigen/Core>
#include <cmath>

namespace driftless::est {

template <typename Scalar, int N>
class UdFactor {
 public:
  using Vector = Eigen::Matrix<Scalar, N, 1>;
  using Matrix = Eigen::Matrix<Scalar, N, N>;
  using Row = Eigen::Matrix<Scalar, 1, N>;

  UdFactor() { set_diagonal(Vector::Zero()); }

  // P = diag(variance).
  void set_diagonal(const Vector& variance) {
    u_.setIdentity();
    d_ = variance;
  }

  [[nodiscard]] const Matrix& u() const { return u_; }
  [[nodiscard]] const Vector& d() const { return d_; }

  // P(i, i) = Σ_{k ≥ i} U(i,k)² D(k).
  [[nodiscard]] Scalar variance(int i) const {
    Scalar sum = d_(i);
    for (int k = i + 1; k < N; ++k) sum += u_(i, k) * u_(i, k) * d_(k);
    return sum;
  }

  // t·P·tᵀ for M rows t, as (tU)·D·(tU)ᵀ: a sum of D-weighted squares, no cancellation.
  template <int M>
  [[nodiscard]] Eigen::Matrix<Scalar, M, M> projected(const Eigen::Matrix<Scalar, M, N>& t) const {
    const Eigen::Matrix<Scalar, M, N> tu = times_u(t);
    Eigen::Matrix<Scalar, M, M> out;
    for (int i = 0; i < M; ++i) {
      for (int j = 0; j <= i; ++j) {
        out(i, j) = (tu.row(i).array() * d_.transpose().array() * tu.row(j).array()).sum();
        out(j, i) = out(i, j);  // exactly symmetric, as a covariance is
      }
    }
    return out;
  }

  // P itself (for tests and diagnostics; the filter never needs it).
  [[nodiscard]] Matrix matrix() const { return u_ * d_.asDiagonal() * u_.transpose(); }

  // t·U for M rows t, using U's unit upper-triangular shape.
  template <int M>
  [[nodiscard]] Eigen::Matrix<Scalar, M, N> times_u(const Eigen::Matrix<Scalar, M, N>& t) const {
    Eigen::Matrix<Scalar, M, N> out;
    for (int j = 0; j < N; ++j) {
      out.col(j) = t.col(j);
      for (int k = 0; k < j; ++k) out.col(j) += t.col(k) * u_(k, j);
    }
    return out;
  }

  // P ← P + q·e_i·e_iᵀ, q ≥ 0.
  void add_variance(int i, Scalar q) {
    if (!(q > Scalar(0))) return;
    Vector a = Vector::Zero();
    a(i) = Scalar(1);
    rank_one(a, q, i);
  }

  // State i multiplied by phi > 0 (a Gauss–Markov decay): P ← Φ·P·Φ with Φ = diag(1, …, phi, …, 1).
  void scale(int i, Scalar phi) {
    for (int k = i + 1; k < N; ++k) u_(i, k) *= phi;
    for (int k = 0; k < i; ++k) u_(k, i) /= phi;
    d_(i) *= phi * phi;
  }

  // State i starts afresh: variance `variance`, uncorrelated with every other state, whose joint
  // covariance stays as it was. Its part in the states before it (column i of U) moves into their
  // own factors as a rank-one update.
  void renew(int i, Scalar variance) {
    Vector a = Vector::Zero();
    for (int k = 0; k < i; ++k) {
      a(k) = u_(k, i);
      u_(k, i) = Scalar(0);
    }
    for (int k = i + 1; k < N; ++k) u_(i, k) = Scalar(0);
    const Scalar weight = d_(i);
    d_(i) = variance;
    if (i > 0) rank_one(a, weight, i - 1);
  }

  // One scalar measurement z = h·x + v, var(v) = r > 0: updates U and D and returns the gain K
  // (x ← x + K·(z − h·x̂)); `innovation_variance` receives h·P·hᵀ + r.
  Vector update(const Row& h, Scalar r, Scalar& innovation_variance) {
    return update_projected(times_u<1>(h), r, innovation_variance);
  }

  // The same update given f = h·U with the factors as they are now (a caller that has just formed
  // h·U for its gate need not form it again).
  Vector update_projected(const Row& f, Scalar r, Scalar& innovation_variance) {
    Vector gain_unscaled = Vector::Zero();
    Scalar alpha_before = r;
    for (int j = 0; j < N; ++j) {
      const Scalar v = d_(j) * f(j);
      const Scalar alpha = alpha_before + f(j) * v;
      const Scalar lambda = -f(j) / alpha_before;
      d_(j) *= alpha_before / alpha;
      for (int k = 0; k < j; ++k) {
        const Scalar u_before = u_(k, j);
        u_(k, j) = u_before + gain_unscaled(k) * lambda;
        gain_unscaled(k) += u_before * v;
      }
      gain_unscaled(j) = v;
      alpha_before = alpha;
    }
    innovation_variance = alpha_before;
    return gain_unscaled / alpha_before;
  }

 private:
  // Agee–Turner: P ← P + c·a·aᵀ, c ≥ 0, a zero beyond index `last`.
  void rank_one(Vector a, Scalar c, int last) {
    for (int j = last; j >= 0; --j) {
      const Scalar s = a(j);
      if (s == Scalar(0)) continue;
      const Scalar d_after = d_(j) + c * s * s;
      if (!(d_after > Scalar(0))) continue;
      const Scalar b = c * s / d_after;
      c *= d_(j) / d_after;
      d_(j) = d_after;
      for (int k = 0; k < j; ++k) {
        a(k) -= s * u_(k, j);
        u_(k, j) += b * a(k);
      }
    }
  }

  Matrix u_;
  Vector d_;
};

}  // namespace driftless::est
