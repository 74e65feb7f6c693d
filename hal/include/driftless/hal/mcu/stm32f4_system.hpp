#pragma once
// Bringing an STM32F405/407 up before any backend runs: the clock tree from the external crystal
// (RM0090 §6.3, §7.3), the peripherals' clocks, and the pins' alternate functions (§8.3.7).
#include <cstdint>
#include <optional>

#include "driftless/hal/mcu/registers.hpp"

namespace driftless::hal::mcu::stm32f4 {

struct ClockTree {
  std::uint32_t sysclk_hz;
  std::uint32_t pclk1_hz;      // APB1: I2C1
  std::uint32_t pclk2_hz;      // APB2: USART1
  std::uint32_t timer1_hz;     // APB1's timers (TIM2): twice PCLK1 when APB1 is divided
};

// The crystal (`hse_hz`, a whole number of MHz from 4 to 26) through the PLL to 168 MHz, AHB
// undivided, APB1 at 42 MHz, APB2 at 84 MHz, 48 MHz for USB; the flash at 5 wait states with its
// caches first. Nothing: the crystal or the PLL did not start within `polls` reads, and the chip
// stays on its 16 MHz internal oscillator (what ClockTree then is: internal_clock_tree()).
std::optional<ClockTree> start_clock_tree(Registers& rcc, Registers& flash, std::uint32_t hse_hz, std::uint32_t polls = 100'000);
constexpr ClockTree internal_clock_tree() { return {16'000'000, 16'000'000, 16'000'000, 16'000'000}; }

// GPIOA, GPIOB, DMA2, TIM2, I2C1, USART1 and SYSCFG, the board image's peripherals.
void enable_board_peripherals(Registers& rcc);

// Pin `pin` of a port to alternate function `af`; I2C pins open-drain with the pull-up.
void set_alternate_function(Registers& gpio, int pin, std::uint32_t af, bool open_drain);

}  // namespace driftless::hal::mcu::stm32f4
