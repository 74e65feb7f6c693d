#include "driftless/hal/mcu/stm32_exti_input.hpp"

#include <cstdint>

#include "driftless/hal/mcu/stm32f4_registers.hpp"

namespace driftless::hal::mcu {

namespace reg = stm32f4;

namespace {

void modify(Registers& r, std::uint32_t offset, std::uint32_t clear, std::uint32_t set) {
  r.write(offset, (r.read(offset) & ~clear) | set);
}

}  // namespace

Stm32ExtiInput::Stm32ExtiInput(const ExtiRegisters& registers, Stm32TimerClock& clock, const ExtiPin& pin)
    : registers_(registers), clock_(clock), pin_(pin) {
  const auto shift2 = static_cast<std::uint32_t>(2 * pin_.pin);
  const std::uint32_t line = 1u << pin_.pin;
  modify(registers_.gpio, reg::gpio::moder, 3u << shift2, reg::gpio::mode_input << shift2);
  // The MPU6050's INT is push-pull by default; the pull-up keeps an unconnected line quiet.
  modify(registers_.gpio, reg::gpio::pupdr, 3u << shift2, reg::gpio::pull_up << shift2);
  const std::uint32_t exticr = reg::syscfg::exticr1 + 4u * static_cast<std::uint32_t>(pin_.pin / 4);
  const auto shift4 = static_cast<std::uint32_t>(4 * (pin_.pin % 4));
  modify(registers_.syscfg, exticr, 0xFu << shift4, static_cast<std::uint32_t>(pin_.port) << shift4);
  const bool rising = pin_.edge == Edge::rising;
  modify(registers_.exti, reg::exti::rtsr, line, rising ? line : 0);
  modify(registers_.exti, reg::exti::ftsr, line, rising ? 0 : line);
  registers_.exti.write(reg::exti::pr, line);  // a stale pending flag from before: cleared by writing 1
  modify(registers_.exti, reg::exti::imr, 0, line);
  registers_.nvic.write(reg::nvic::iser(pin_.irq), reg::nvic::bit(pin_.irq));
}

void Stm32ExtiInput::on_interrupt() {
  const std::uint32_t line = 1u << pin_.pin;
  if ((registers_.exti.read(reg::exti::pr) & line) == 0) return;  // a shared vector, another line's edge
  const std::uint32_t stamp = clock_.count();
  registers_.exti.write(reg::exti::pr, line);
  const std::uint32_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) >= kQueueSize) {
    lost_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  stamps_[head % kQueueSize] = stamp;
  head_.store(head + 1, std::memory_order_release);
}

EdgeWait Stm32ExtiInput::wait_edge(TimeNs timeout, EdgeEvent& event) {
  const TimeNs start = clock_.now();
  const TimeNs deadline = timeout > INT64_MAX - start ? INT64_MAX : start + timeout;
  for (;;) {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) != tail) {
      // now() first, so that the stamp lies within the window at_count() places correctly.
      clock_.now();
      event.timestamp = clock_.at_count(stamps_[tail % kQueueSize]);
      event.edge = pin_.edge;
      tail_.store(tail + 1, std::memory_order_release);
      return EdgeWait::edge;
    }
    if (clock_.now() >= deadline) return EdgeWait::timeout;
  }
}

bool Stm32ExtiInput::level() { return (registers_.gpio.read(reg::gpio::idr) & (1u << pin_.pin)) != 0; }

}  // namespace driftless::hal::mcu
