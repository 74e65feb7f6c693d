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
//
// A clock that steps (a timer set back, or one that leapt ahead) moves the bounds far beyond any
// read interval: a sample read before it was taken, or a bound seconds past an estimate that only
// creeps. A step back of more than 20 periods is always that. A bound far ahead can also be a chip
// that produced nothing for a while (a freeze, which the driver waits out for up to 200 ms, or
// samples a burst read lost in a stall): ahead counts as a step only beyond 100 periods (0.5 s
// at 200 Hz), and only where every record has a bound of its own (FIFO reads). A smaller step
// ahead is crept up on as before. Before, a step back went into the stream as time running backwards
// and a step ahead as samples spaced by the creep (0.1 % too long on the unit measured) until the
// estimate had crept the whole step (~950 s for 1 s). Such a step is reported (stamp() returns with `step()` set to
// its size) and the estimate starts again from the bound, so the caller can re-base its time.
#include <algorithm>
#include <cstdlib>

#include "driftless/hal/clock.hpp"

namespace driftless::fw {

class SampleClock {
 public:
  // `creep` must exceed the largest relative clock error of the chip (MPU6050: ~0.1 %).
  explicit SampleClock(hal::TimeNs period, double creep = 2e-3)
      : step_(period + static_cast<hal::TimeNs>(static_cast<double>(period) * creep)),
        back_limit_(20 * period),
        ahead_limit_(100 * period) {}

  // `lower_bound` 0: not known. When the bounds cross (the driver's bound for an older FIFO
  // record is itself an estimate) the lower one wins: it is a fact about the chip.
  hal::TimeNs stamp(hal::TimeNs upper_bound, hal::TimeNs lower_bound = 0) {
    clock_step_ = 0;
    const hal::TimeNs off = upper_bound - (last_ + step_);
    if (started_ && (off < -back_limit_ || (forward_steps_ && off > ahead_limit_))) {
      clock_step_ = upper_bound - (last_ + step_);
      started_ = false;
    }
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
  // Whether a bound far ahead of the estimate is a clock step (FIFO reads) or may be lost samples.
  void detect_forward_steps(bool on) { forward_steps_ = on; }
  // How far the clock stepped at the last stamp() (its bound against the estimate), or 0.
  hal::TimeNs clock_step() const { return clock_step_; }

 private:
  hal::TimeNs step_;
  hal::TimeNs back_limit_;
  hal::TimeNs ahead_limit_;
  hal::TimeNs last_ = 0;
  hal::TimeNs clock_step_ = 0;
  bool forward_steps_ = true;
  bool started_ = false;
};

}  // namespace driftless::fw
