#include "bias_knots.hpp"

#include <algorithm>
#include <cmath>

namespace driftless::cal {

BiasKnots::BiasKnots(const std::vector<Span>& spans, double spacing_s) {
  for (const Span& span : spans) {
    Chain chain;
    chain.first_knot = knot_count_;
    const double length = std::max(0.0, span.end_s - span.start_s);
    const int intervals = std::max(1, static_cast<int>(std::ceil(length / spacing_s)));
    chain.knots = intervals + 1;
    chain.start_s = span.start_s;
    chain.spacing_s = std::max(length, 1e-9) / intervals;
    knot_count_ += chain.knots;
    chains_.push_back(chain);
  }
}

BiasKnots::Weights BiasKnots::at(int run, double t_s) const {
  const Chain& c = chains_[static_cast<std::size_t>(run)];
  const double u = std::clamp((t_s - c.start_s) / c.spacing_s, 0.0, static_cast<double>(c.knots - 1));
  const int k = std::min(static_cast<int>(u), c.knots - 2);
  const double frac = u - k;
  return {c.first_knot + k, c.first_knot + k + 1, 1.0 - frac, frac};
}

Eigen::MatrixXd BiasKnots::prior_information(double random_walk_density, double initial_sigma) const {
  const int n = parameter_count();
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
  for (const Chain& c : chains_) {
    const double first = 1.0 / (initial_sigma * initial_sigma);
    const double step = 1.0 / (random_walk_density * random_walk_density * c.spacing_s);
    for (int axis = 0; axis < 3; ++axis) {
      p(3 * c.first_knot + axis, 3 * c.first_knot + axis) += first;
      for (int k = c.first_knot; k + 1 < c.first_knot + c.knots; ++k) {
        const int a = 3 * k + axis;
        const int b = 3 * (k + 1) + axis;
        p(a, a) += step;
        p(b, b) += step;
        p(a, b) -= step;
        p(b, a) -= step;
      }
    }
  }
  return p;
}

}  // namespace driftless::cal
