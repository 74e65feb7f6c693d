#pragma once
// The board's monotonic clock: a 32-bit general-purpose timer (TIM2 or TIM5 of an STM32F4) counting
// the timer clock undivided, extended to 64 bits in software. At 84 MHz the counter wraps every
// 51 s; now() sees every wrap as long as it is called more often than that, which the superloop
// does on every pass. Counter readings taken elsewhere (an interrupt's time stamp) are placed on
// the same time base by at_count(), within ±25 s of the latest now().
#include <cstdint>

#include "driftless/hal/clock.hpp"
#include "driftless/hal/mcu/registers.hpp"

namespace driftless::hal::mcu {

class Stm32TimerClock final : public MonotonicClock {
 public:
  // Starts the timer counting from 0 at `timer_clock_hz` (prescaler 1, the full 32-bit period).
  Stm32TimerClock(Registers& timer, std::uint32_t timer_clock_hz);

  TimeNs now() override;
  // Busy-waits: the loop has nothing else to do until its next deadline.
  void sleep_until(TimeNs deadline) override;

  // The raw counter, for time stamps taken where a call to now() would be too long (an interrupt).
  std::uint32_t count();
  // A count() reading on this clock's time base.
  TimeNs at_count(std::uint32_t count) const;

 private:
  TimeNs ticks_to_ns(std::int64_t ticks) const;

  Registers& timer_;
  std::uint32_t timer_clock_hz_;
  std::uint32_t last_count_ = 0;
  std::int64_t ticks_ = 0;  // extended count at last_count_
};

}  // namespace driftless::hal::mcu
