#pragma once
// Estimates the true sampling instants of one free-running sensor. The driver can only say that
// a FIFO sample was taken no later than the read that returned it (it stamps the newest sample
// with the read time), an upper bound that is up to one period late depending on where the
// sensor's sampling phase falls against the poll. Near the phase where a sample lands just
// before or just after the read, that bound flips by a whole period from one read to the next,
// and pairing two sensors on it would chatter. The filter keeps the instants evenly spaced —
// each is the previous one plus a period stretched by a creep larger than any chip's clock
// error — and never later than the bound, so the estimate moves continuously and rides just
// above the true instant.
//
// Spacing by one period holds only while no sample is missing. In data-ready (burst) mode a
// sample is lost whenever the chip's data-ready comes twice between two reads; spacing on
// regardless put the estimate a whole period early for each one, the creep won back a period
// only every ~1000 samples, and the estimate fell ever further behind (issue 15: 0.64 s after
// 76 s, when the other sensor's queue overflowed and pairing stopped for good). So the estimate
// is also never earlier than the instant the driver knows the sample came after (the chip last
// held nothing unread), and a gap that puts it there skips whole periods: whatever is lost, the
// estimate stays within one read interval of the true instant.
#include <algorithm>

#include "driftless/hal/clock.hpp"

namespace driftless::fw {

class SampleClock {
 public:
  // `creep` must exceed the largest relative clock error of the chip (MPU6050: ~0.1 %).
  explicit SampleClock(hal::TimeNs period, double creep = 2e-3)
      : step_(period + static_cast<hal::TimeNs>(static_cast<double>(period) * creep)) {}

  // `lower_bound` 0: not known. When the bounds cross (the driver's bound for an older FIFO
  // record is itself an estimate) the lower one wins: it is a fact about the chip.
  hal::TimeNs stamp(hal::TimeNs upper_bound, hal::TimeNs lower_bound = 0) {
    hal::TimeNs predicted = started_ ? last_ + step_ : upper_bound;
    // Before the lower bound, samples are certainly missing: skip whole periods, which keeps the
    // sampling phase the estimate had learnt.
    if (predicted <= lower_bound) predicted += ((lower_bound - predicted) / step_ + 1) * step_;
    last_ = std::max(std::min(predicted, upper_bound), lower_bound);
    started_ = true;
    return last_;
  }
  // The sensor's FIFO history was lost (re-initialised, flushed): start from the bound again.
  void reset() { started_ = false; }

 private:
  hal::TimeNs step_;
  hal::TimeNs last_ = 0;
  bool started_ = false;
};

}  // namespace driftless::fw
