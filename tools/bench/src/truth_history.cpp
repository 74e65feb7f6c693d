#include "truth_history.hpp"

#include <cmath>

namespace driftless::bench {

const sim::TruthSample* TruthHistory::nearest(double abs_t_s) const {
  const sim::TruthSample* best = nullptr;
  for (const sim::TruthSample& t : samples_) {
    if (best == nullptr || std::abs(t.t_s - abs_t_s) < std::abs(best->t_s - abs_t_s)) best = &t;
  }
  return best;
}

}  // namespace driftless::bench
