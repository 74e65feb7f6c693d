#pragma once
// The simulator's most recent truth samples, so a stream sample is scored against the truth nearest
// to it in time. Until the first truth arrives there is none, and a sample cannot be scored.
#include <cstddef>
#include <deque>

#include "driftless/sim_hal/truth.hpp"

namespace driftless::bench {

class TruthHistory {
 public:
  static constexpr std::size_t kCapacity = 16;

  void add(const sim::TruthSample& t) {
    samples_.push_back(t);
    if (samples_.size() > kCapacity) samples_.pop_front();
  }
  // The kept truth nearest to `abs_t_s` (sim-clock seconds), or null when none has arrived.
  const sim::TruthSample* nearest(double abs_t_s) const;
  const sim::TruthSample* latest() const { return samples_.empty() ? nullptr : &samples_.back(); }
  std::size_t size() const { return samples_.size(); }

 private:
  std::deque<sim::TruthSample> samples_;
};

}  // namespace driftless::bench
