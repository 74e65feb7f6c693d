// The STM32F405/407's 82 interrupt vectors (RM0090 Table 61), behind the processor's sixteen in
// startup_m4f.cpp. The four the board image enables are weak here and defined by its main; any
// other interrupt, which nothing enabled, stops the image (a board resets).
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

using Handler = void (*)();

[[gnu::section(".isr_vector.irq"), gnu::used]] const Handler interrupts[82] = {
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 3
    unexpected_interrupt, unexpected_interrupt,
    EXTI0_IRQHandler,  // 6
    EXTI1_IRQHandler,  // 7
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 11
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 15
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 19
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 23
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 27
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 31
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 35
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 39
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 43
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 47
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 51
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 55
    unexpected_interrupt, unexpected_interrupt,
    DMA2_Stream2_IRQHandler,  // 58
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 62
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 66
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,
    DMA2_Stream7_IRQHandler,  // 70
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 74
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 78
    unexpected_interrupt, unexpected_interrupt, unexpected_interrupt,  // to 81
};

}  // namespace
