#include "driftless/estimator/ud_factor.hpp"

#include <gtest/gtest.h>

#include <random>

namespace driftless::est {
namespace {

constexpr int kN = 8;
using Factor = UdFactor<double, kN>;
using Matrix = Factor::Matrix;
using Vector = Factor::Vector;
using Row = Factor::Row;

void expect_near_matrix(const Matrix& actual, const Matrix& expected, const char* after) {
  const double scale = expected.cwiseAbs().maxCoeff();
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), 1e-12 * scale) << "after " << after << "\nactual\n"
                                                                       << actual << "\nexpected\n"
                                                                       << expected;
}

// Every operation against the same operation done on P itself, over a long random sequence that
// builds up correlations between all states.
TEST(UdFactor, EveryOperationMatchesTheCovarianceItStandsFor) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> state(0, kN - 1);
  Vector prior;
  for (int i = 0; i < kN; ++i) prior(i) = 0.5 + 0.1 * i;
  Factor factor;
  factor.set_diagonal(prior);
  Matrix p = prior.asDiagonal();
  expect_near_matrix(factor.matrix(), p, "set_diagonal");
  for (int step = 0; step < 400; ++step) {
    switch (step % 4) {
      case 0: {
        Row h;
        for (int i = 0; i < kN; ++i) h(i) = normal(rng);
        const double r = 0.01 + 0.1 * std::abs(normal(rng));
        double innovation_variance = 0.0;
        const Vector gain = factor.update(h, r, innovation_variance);
        const double s = (h * p * h.transpose()).value() + r;
        const Vector expected_gain = p * h.transpose() / s;
        EXPECT_NEAR(innovation_variance, s, 1e-12 * s);
        EXPECT_LT((gain - expected_gain).cwiseAbs().maxCoeff(), 1e-11 * expected_gain.cwiseAbs().maxCoeff());
        p -= expected_gain * h * p;
        p = 0.5 * (p + p.transpose()).eval();
        expect_near_matrix(factor.matrix(), p, "update");
        break;
      }
      case 1: {
        const int i = state(rng);
        const double q = 0.05 * std::abs(normal(rng));
        factor.add_variance(i, q);
        p(i, i) += q;
        expect_near_matrix(factor.matrix(), p, "add_variance");
        break;
      }
      case 2: {
        const int i = state(rng);
        const double phi = 0.5 + 0.4 * std::abs(std::tanh(normal(rng)));
        factor.scale(i, phi);
        p.row(i) *= phi;
        p.col(i) *= phi;
        expect_near_matrix(factor.matrix(), p, "scale");
        break;
      }
      case 3: {
        const int i = state(rng);
        const double v = 0.2 + std::abs(normal(rng));
        factor.renew(i, v);
        p.row(i).setZero();
        p.col(i).setZero();
        p(i, i) = v;
        expect_near_matrix(factor.matrix(), p, "renew");
        break;
      }
    }
    for (int i = 0; i < kN; ++i) {
      EXPECT_GE(factor.d()(i), 0.0);
      EXPECT_NEAR(factor.variance(i), p(i, i), 1e-12 * p.diagonal().maxCoeff());
    }
  }
  Eigen::Matrix<double, 3, kN> t;
  for (int i = 0; i < t.size(); ++i) t.data()[i] = normal(rng);
  const Eigen::Matrix3d projected = factor.projected(t);
  const Eigen::Matrix3d expected = t * p * t.transpose();
  EXPECT_LT((projected - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
}

// The case the factors exist for: two states each uncertain to 0.35, their difference measured
// to 1e-3 a thousand times over. In single precision the difference's variance (about 3e-9) is
// below the rounding of P's large entries (6e-8 · 0.12); the factors keep it to a few percent.
TEST(UdFactor, FloatKeepsAVarianceFarBelowTheRoundingOfTheLargeOnes) {
  UdFactor<float, 2> factor;
  factor.set_diagonal(Eigen::Vector2f(0.1225f, 0.1225f));
  const Eigen::RowVector2f h(1.0f, -1.0f);
  const float r = 3e-6f;
  for (int k = 0; k < 1000; ++k) {
    float innovation_variance = 0.0f;
    factor.update(h, r, innovation_variance);
  }
  const double difference_variance = factor.projected(Eigen::Matrix<float, 1, 2>(h))(0, 0);
  // Exactly: 1 / (1/(2·0.1225) + 1000/r) in double.
  const double expected = 1.0 / (1.0 / (2.0 * 0.1225) + 1000.0 / 3e-6);
  EXPECT_NEAR(difference_variance, expected, 0.02 * expected);
  EXPECT_GT(factor.d().minCoeff(), 0.0f);
}

}  // namespace
}  // namespace driftless::est
