#pragma once
// A sensor bias that wanders during a recording: values at knots every few tens of seconds,
// linear in between, with a random-walk prior on the step between knots (σ² = K²·Δt per axis)
// and the turn-on range as prior on the first knot. Each recording has its own chain: a power
// cycle draws a new turn-on bias.
#include <vector>

#include <Eigen/Core>

namespace driftless::cal {

class BiasKnots {
 public:
  struct Span {
    double start_s = 0.0;
    double end_s = 0.0;
  };

  // spans[r]: the time covered by run r (may be empty for a run without windows).
  BiasKnots(const std::vector<Span>& spans, double spacing_s);

  [[nodiscard]] int parameter_count() const { return 3 * knot_count_; }

  struct Weights {
    int knot0 = 0;
    int knot1 = 0;
    double weight0 = 1.0;
    double weight1 = 0.0;
  };
  [[nodiscard]] Weights at(int run, double t_s) const;

  // The quadratic prior as xᵀ·P·x over this block's parameters.
  [[nodiscard]] Eigen::MatrixXd prior_information(double random_walk_density, double initial_sigma) const;

 private:
  struct Chain {
    int first_knot = 0;
    int knots = 0;
    double start_s = 0.0;
    double spacing_s = 0.0;
  };
  std::vector<Chain> chains_;
  int knot_count_ = 0;
};

}  // namespace driftless::cal
