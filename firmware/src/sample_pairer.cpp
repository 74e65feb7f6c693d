#include "driftless/firmware/sample_pairer.hpp"

namespace driftless::fw {

void SamplePairer::push(int sensor, const drv::ImuSample& sample) {
  if (!queue_[static_cast<std::size_t>(sensor)].push(sample)) {
    ++overflow_drops_;
    ++drops_since_pair_;
  }
}

bool SamplePairer::pop(SamplePair& pair) {
  auto& q1 = queue_[0];
  auto& q2 = queue_[1];
  while (!q1.empty() && !q2.empty()) {
    const hal::TimeNs t1 = q1.front().timestamp;
    const hal::TimeNs t2 = q2.front().timestamp;
    if (t2 - t1 < earliest_) {
      q2.pop();  // sensor 2's head is older than anything sensor 1 still has
      ++unpaired_drops_;
      ++drops_since_pair_;
    } else if (t2 - t1 > latest_) {
      q1.pop();
      ++unpaired_drops_;
      ++drops_since_pair_;
    } else {
      pair.sensor[0] = q1.front();
      pair.sensor[1] = q2.front();
      q1.pop();
      q2.pop();
      drops_since_pair_ = 0;
      return true;
    }
  }
  return false;
}

bool SamplePairer::pop_single(int sensor, drv::ImuSample& sample) {
  auto& q = queue_[static_cast<std::size_t>(sensor)];
  if (q.empty()) return false;
  sample = q.front();
  q.pop();
  return true;
}

void SamplePairer::clear(int sensor) { queue_[static_cast<std::size_t>(sensor)].clear(); }

}  // namespace driftless::fw
