#include "driftless/hal/mcu/stm32_timer_clock.hpp"

#include "driftless/hal/mcu/stm32f4_registers.hpp"

namespace driftless::hal::mcu {

namespace tim = stm32f4::tim;

Stm32TimerClock::Stm32TimerClock(Registers& timer, std::uint32_t timer_clock_hz) : timer_(timer), timer_clock_hz_(timer_clock_hz) {
  timer_.write(tim::cr1, 0);
  timer_.write(tim::psc, 0);
  timer_.write(tim::arr, 0xFFFF'FFFFu);
  timer_.write(tim::cnt, 0);
  // The update event loads the prescaler (it is buffered) and clears the counter.
  timer_.write(tim::egr, tim::egr_ug);
  timer_.write(tim::cr1, tim::cr1_cen);
  last_count_ = timer_.read(tim::cnt);
  ticks_ = 0;
}

TimeNs Stm32TimerClock::ticks_to_ns(std::int64_t ticks) const {
  // Whole seconds and the remainder apart: ticks · 1e9 alone would overflow after 109 days at 84 MHz.
  const std::int64_t hz = timer_clock_hz_;
  return (ticks / hz) * kNsPerSecond + (ticks % hz) * kNsPerSecond / hz;
}

TimeNs Stm32TimerClock::now() {
  const std::uint32_t count = timer_.read(tim::cnt);
  ticks_ += static_cast<std::uint32_t>(count - last_count_);  // modulo 2³²: one wrap at most since the last call
  last_count_ = count;
  return ticks_to_ns(ticks_);
}

std::uint32_t Stm32TimerClock::count() { return timer_.read(tim::cnt); }

TimeNs Stm32TimerClock::at_count(std::uint32_t count) const {
  // The signed distance from the latest reading: a stamp from just before it is negative.
  const auto distance = static_cast<std::int32_t>(count - last_count_);
  return ticks_to_ns(ticks_ + distance);
}

void Stm32TimerClock::sleep_until(TimeNs deadline) {
  while (now() < deadline) {
  }
}

}  // namespace driftless::hal::mcu
