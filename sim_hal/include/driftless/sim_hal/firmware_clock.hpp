#pragma once
// The clock the firmware reads on the simulated unit: the virtual clock plus an offset that a
// clock fault steps (a timer that jumps, or slips back by ticks it lost). The chips, the bus and
// the physics keep the virtual clock; the data-ready lines stamp their edges on this one, as a
// kernel stamps line events on the clock the firmware reads.
#include <algorithm>

#include "driftless/hal/clock.hpp"
#include "driftless/sim_hal/virtual_clock.hpp"

namespace driftless::sim {

class FirmwareClock final : public hal::MonotonicClock {
 public:
  explicit FirmwareClock(VirtualClock& clock) : clock_(clock) {}

  hal::TimeNs now() override { return clock_.now() + offset_; }
  void sleep_until(hal::TimeNs deadline) override { clock_.advance_to(std::max(clock_.now(), deadline - offset_)); }

  // What this clock reads at virtual time t.
  hal::TimeNs at(hal::TimeNs virtual_t) const { return virtual_t + offset_; }
  void step(hal::TimeNs by) { offset_ += by; }
  hal::TimeNs offset() const { return offset_; }

 private:
  VirtualClock& clock_;
  hal::TimeNs offset_ = 0;
};

}  // namespace driftless::sim
