#pragma once
// A data-ready line on an STM32F4 EXTI interrupt: the pin an input with pull-up, routed to its
// EXTI line through SYSCFG, the chosen edge enabled, the interrupt unmasked in the EXTI and the
// NVIC. The interrupt handler (on_interrupt, called from the vector) only stamps the edge with
// the timer clock's counter and queues it; wait_edge() takes queued edges in order, on the
// clock's time base. Edges that find the queue full are counted, never silently lost.
#include <array>
#include <atomic>
#include <cstdint>

#include "driftless/hal/gpio.hpp"
#include "driftless/hal/mcu/registers.hpp"
#include "driftless/hal/mcu/stm32_timer_clock.hpp"

namespace driftless::hal::mcu {

struct ExtiPin {
  int port = 1;  // 0 = GPIOA, 1 = GPIOB, …
  int pin = 0;   // 0…15, also the EXTI line
  Edge edge = Edge::rising;
  int irq = 6;   // the NVIC interrupt of that line (EXTI0 = 6, EXTI1 = 7, …; RM0090 Table 61)
};

struct ExtiRegisters {
  Registers& gpio;  // the pin's port
  Registers& syscfg;
  Registers& exti;
  Registers& nvic;
};

class Stm32ExtiInput final : public EdgeInput {
 public:
  Stm32ExtiInput(const ExtiRegisters& registers, Stm32TimerClock& clock, const ExtiPin& pin);

  EdgeWait wait_edge(TimeNs timeout, EdgeEvent& event) override;
  bool level() override;

  // From the line's interrupt vector: stamps and queues the edge if this line's flag is pending.
  void on_interrupt();
  std::uint32_t edges_lost() const { return lost_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint32_t kQueueSize = 16;  // a power of two: the indices wrap freely

  ExtiRegisters registers_;
  Stm32TimerClock& clock_;
  ExtiPin pin_;
  std::array<std::uint32_t, kQueueSize> stamps_{};
  // Written by the interrupt (head) and by the loop (tail) only.
  std::atomic<std::uint32_t> head_{0};
  std::atomic<std::uint32_t> tail_{0};
  std::atomic<std::uint32_t> lost_{0};
};

}  // namespace driftless::hal::mcu
