// The STM32F405/407's 82 interrupt vectors (RM0090 Table 61), behind the processor's sixteen in
// startup_m4f.cpp. The four the board image enables are weak here and defined by its main; any
// other interrupt, which nothing enabled, stops the image (a board resets).
#include <array>
#include <cstddef>

#include "driftless/hal/mcu/stm32f4_registers.hpp"
#include "mcu_runtime.hpp"

extern "C" {
void unexpected_interrupt();
void EXTI0_IRQHandler() __attribute__((weak, alias("unexpected_interrupt")));
void EXTI1_IRQHandler() __attribute__((weak, alias("unexpected_interrupt")));
void DMA2_Stream2_IRQHandler() __attribute__((weak, alias("unexpected_interrupt")));
void DMA2_Stream7_IRQHandler() __attribute__((weak, alias("unexpected_interrupt")));
}

extern "C" void unexpected_interrupt() { driftless::mcu::mcu_stop("an interrupt nothing enabled"); }

namespace {

namespace irq = driftless::hal::mcu::stm32f4::irq;
using Handler = void (*)();
constexpr std::size_t kInterrupts = 82;

// Every vector stops the image but the four the board enables.
constexpr std::array<Handler, kInterrupts> interrupt_table() {
  std::array<Handler, kInterrupts> table{};
  table.fill(unexpected_interrupt);
  table[irq::exti0] = EXTI0_IRQHandler;
  table[irq::exti1] = EXTI1_IRQHandler;
  table[irq::dma2_stream2] = DMA2_Stream2_IRQHandler;
  table[irq::dma2_stream7] = DMA2_Stream7_IRQHandler;
  return table;
}

[[gnu::section(".isr_vector.irq"), gnu::used]] const std::array<Handler, kInterrupts> interrupts = interrupt_table();

}  // namespace
