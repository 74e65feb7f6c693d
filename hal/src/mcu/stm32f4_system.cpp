#include "driftless/hal/mcu/stm32f4_system.hpp"

#include "driftless/hal/mcu/stm32f4_registers.hpp"

namespace driftless::hal::mcu::stm32f4 {

namespace {

bool wait_for(Registers& r, std::uint32_t offset, std::uint32_t mask, std::uint32_t value, std::uint32_t polls) {
  for (std::uint32_t i = 0; i < polls; ++i) {
    if ((r.read(offset) & mask) == value) return true;
  }
  return false;
}

}  // namespace

std::optional<ClockTree> start_clock_tree(Registers& rcc_registers, Registers& flash_registers, std::uint32_t hse_hz, std::uint32_t polls) {
  const std::uint32_t m = hse_hz / 1'000'000;
  if (hse_hz % 1'000'000 != 0 || m < 4 || m > 26) return std::nullopt;
  rcc_registers.write(rcc::cr, rcc_registers.read(rcc::cr) | rcc::cr_hseon);
  if (!wait_for(rcc_registers, rcc::cr, rcc::cr_hserdy, rcc::cr_hserdy, polls)) {
    rcc_registers.write(rcc::cr, rcc_registers.read(rcc::cr) & ~rcc::cr_hseon);
    return std::nullopt;
  }
  // VCO input 1 MHz (M), VCO 336 MHz (N), SYSCLK = VCO / 2 (P = 0b00), USB = VCO / 7 (Q).
  constexpr std::uint32_t n = 336, q = 7;
  rcc_registers.write(rcc::pllcfgr, m | (n << 6) | (0u << 16) | rcc::pllcfgr_src_hse | (q << 24));
  rcc_registers.write(rcc::cr, rcc_registers.read(rcc::cr) | rcc::cr_pllon);
  if (!wait_for(rcc_registers, rcc::cr, rcc::cr_pllrdy, rcc::cr_pllrdy, polls)) {
    rcc_registers.write(rcc::cr, rcc_registers.read(rcc::cr) & ~(rcc::cr_pllon | rcc::cr_hseon));
    return std::nullopt;
  }
  // §3.5.1 Table 10: 5 wait states from 150 to 168 MHz at 2.7–3.6 V; set before the clock rises.
  flash_registers.write(flash::acr, flash::acr_prften | flash::acr_icen | flash::acr_dcen | 5u);
  if (!wait_for(flash_registers, flash::acr, flash::acr_latency_mask, 5u, polls)) return std::nullopt;
  rcc_registers.write(rcc::cfgr, rcc::cfgr_ppre1_div4 | rcc::cfgr_ppre2_div2);
  rcc_registers.write(rcc::cfgr, rcc::cfgr_ppre1_div4 | rcc::cfgr_ppre2_div2 | rcc::cfgr_sw_pll);
  if (!wait_for(rcc_registers, rcc::cfgr, rcc::cfgr_sws_mask, rcc::cfgr_sws_pll, polls)) return std::nullopt;
  return ClockTree{168'000'000, 42'000'000, 84'000'000, 84'000'000};
}

void enable_board_peripherals(Registers& rcc_registers) {
  rcc_registers.write(rcc::ahb1enr, rcc_registers.read(rcc::ahb1enr) | rcc::ahb1_gpioa | rcc::ahb1_gpiob | rcc::ahb1_dma2);
  rcc_registers.write(rcc::apb1enr, rcc_registers.read(rcc::apb1enr) | rcc::apb1_tim2 | rcc::apb1_i2c1);
  rcc_registers.write(rcc::apb2enr, rcc_registers.read(rcc::apb2enr) | rcc::apb2_usart1 | rcc::apb2_syscfg);
  // §7.3.10: two cycles after a clock is enabled before its peripheral's registers respond.
  static_cast<void>(rcc_registers.read(rcc::apb2enr));
  static_cast<void>(rcc_registers.read(rcc::apb2enr));
}

void set_alternate_function(Registers& gpio_registers, int pin, std::uint32_t af, bool open_drain) {
  const auto p = static_cast<std::uint32_t>(pin);
  const auto modify = [&](std::uint32_t offset, std::uint32_t clear, std::uint32_t set) {
    gpio_registers.write(offset, (gpio_registers.read(offset) & ~clear) | set);
  };
  const std::uint32_t afr = p < 8 ? gpio::afrl : gpio::afrh;
  modify(afr, 0xFu << (4 * (p % 8)), (af & 0xFu) << (4 * (p % 8)));
  modify(gpio::otyper, 1u << p, open_drain ? 1u << p : 0u);
  modify(gpio::ospeedr, 3u << (2 * p), gpio::speed_high << (2 * p));
  modify(gpio::pupdr, 3u << (2 * p), open_drain ? gpio::pull_up << (2 * p) : 0u);
  modify(gpio::moder, 3u << (2 * p), gpio::mode_alternate << (2 * p));
}

}  // namespace driftless::hal::mcu::stm32f4
