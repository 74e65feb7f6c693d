#pragma once
// The STM32F405/407 peripherals the board image uses: base addresses, register offsets and bits,
// from the reference manual RM0090 (rev 19), only as far as the backends use them. Section numbers
// name where each comes from.
#include <cstdint>

namespace driftless::hal::mcu::stm32f4 {

// §2.3 memory map.
namespace base {
inline constexpr std::uintptr_t tim2 = 0x4000'0000u;
inline constexpr std::uintptr_t i2c1 = 0x4000'5400u;
inline constexpr std::uintptr_t usart1 = 0x4001'1000u;
inline constexpr std::uintptr_t syscfg = 0x4001'3800u;
inline constexpr std::uintptr_t exti = 0x4001'3C00u;
inline constexpr std::uintptr_t gpioa = 0x4002'0000u;
inline constexpr std::uintptr_t gpiob = 0x4002'0400u;
inline constexpr std::uintptr_t rcc = 0x4002'3800u;
inline constexpr std::uintptr_t flash = 0x4002'3C00u;
inline constexpr std::uintptr_t dma2 = 0x4002'6400u;
inline constexpr std::uintptr_t nvic = 0xE000'E100u;  // ISER0; ARMv7-M ARM B3.4
}  // namespace base

// §7.3 RCC and §3.9 the flash interface's ACR.
namespace rcc {
inline constexpr std::uint32_t cr = 0x00, pllcfgr = 0x04, cfgr = 0x08, ahb1enr = 0x30, apb1enr = 0x40, apb2enr = 0x44;
inline constexpr std::uint32_t cr_hseon = 1u << 16, cr_hserdy = 1u << 17, cr_pllon = 1u << 24, cr_pllrdy = 1u << 25;
inline constexpr std::uint32_t pllcfgr_src_hse = 1u << 22;
inline constexpr std::uint32_t cfgr_sw_mask = 3u, cfgr_sw_pll = 2u, cfgr_sws_mask = 3u << 2, cfgr_sws_pll = 2u << 2;
inline constexpr std::uint32_t cfgr_ppre1_div4 = 0b101u << 10, cfgr_ppre2_div2 = 0b100u << 13;
inline constexpr std::uint32_t ahb1_gpioa = 1u << 0, ahb1_gpiob = 1u << 1, ahb1_dma2 = 1u << 22;
inline constexpr std::uint32_t apb1_tim2 = 1u << 0, apb1_i2c1 = 1u << 21;
inline constexpr std::uint32_t apb2_usart1 = 1u << 4, apb2_syscfg = 1u << 14;
}  // namespace rcc
namespace flash {
inline constexpr std::uint32_t acr = 0x00;
inline constexpr std::uint32_t acr_prften = 1u << 8, acr_icen = 1u << 9, acr_dcen = 1u << 10, acr_latency_mask = 7u;
}  // namespace flash

// §27.6 I2C (the F4's first-generation I2C peripheral).
namespace i2c {
inline constexpr std::uint32_t cr1 = 0x00, cr2 = 0x04, oar1 = 0x08, dr = 0x10, sr1 = 0x14, sr2 = 0x18, ccr = 0x1C, trise = 0x20;
inline constexpr std::uint32_t cr1_pe = 1u << 0, cr1_start = 1u << 8, cr1_stop = 1u << 9, cr1_ack = 1u << 10, cr1_pos = 1u << 11,
                               cr1_swrst = 1u << 15;
inline constexpr std::uint32_t cr2_freq_mask = 0x3Fu;
inline constexpr std::uint32_t sr1_sb = 1u << 0, sr1_addr = 1u << 1, sr1_btf = 1u << 2, sr1_rxne = 1u << 6, sr1_txe = 1u << 7,
                               sr1_berr = 1u << 8, sr1_arlo = 1u << 9, sr1_af = 1u << 10, sr1_ovr = 1u << 11;
inline constexpr std::uint32_t sr1_errors = sr1_berr | sr1_arlo | sr1_af | sr1_ovr;
inline constexpr std::uint32_t sr2_msl = 1u << 0, sr2_busy = 1u << 1, sr2_tra = 1u << 2;
inline constexpr std::uint32_t ccr_fast = 1u << 15, ccr_duty = 1u << 14, ccr_mask = 0xFFFu;
}  // namespace i2c

// §18.4 general-purpose timers TIM2..TIM5 (TIM2 and TIM5 count in 32 bits).
namespace tim {
inline constexpr std::uint32_t cr1 = 0x00, egr = 0x14, cnt = 0x24, psc = 0x28, arr = 0x2C;
inline constexpr std::uint32_t cr1_cen = 1u << 0, egr_ug = 1u << 0;
}  // namespace tim

// §8.4 GPIO.
namespace gpio {
inline constexpr std::uint32_t moder = 0x00, otyper = 0x04, ospeedr = 0x08, pupdr = 0x0C, idr = 0x10, afrl = 0x20, afrh = 0x24;
inline constexpr std::uint32_t mode_input = 0b00, mode_alternate = 0b10;
inline constexpr std::uint32_t speed_high = 0b10;
inline constexpr std::uint32_t pull_up = 0b01;
}  // namespace gpio

// §9.2 SYSCFG: which port drives each EXTI line, four bits per line in EXTICR1..4.
namespace syscfg {
inline constexpr std::uint32_t exticr1 = 0x08;
}  // namespace syscfg

// §12.3 EXTI.
namespace exti {
inline constexpr std::uint32_t imr = 0x00, rtsr = 0x08, ftsr = 0x0C, pr = 0x14;
}  // namespace exti

// §30.6 USART.
namespace usart {
inline constexpr std::uint32_t sr = 0x00, dr = 0x04, brr = 0x08, cr1 = 0x0C, cr2 = 0x10, cr3 = 0x14;
inline constexpr std::uint32_t sr_pe = 1u << 0, sr_fe = 1u << 1, sr_nf = 1u << 2, sr_ore = 1u << 3, sr_rxne = 1u << 5,
                               sr_tc = 1u << 6, sr_txe = 1u << 7;
inline constexpr std::uint32_t cr1_re = 1u << 2, cr1_te = 1u << 3, cr1_ue = 1u << 13;
inline constexpr std::uint32_t cr3_dmar = 1u << 6, cr3_dmat = 1u << 7;
}  // namespace usart

// §10.5 DMA: LISR/HISR hold streams 0–3 / 4–7, six flag bits per stream at 0, 6, 16, 22.
namespace dma {
inline constexpr std::uint32_t lisr = 0x00, hisr = 0x04, lifcr = 0x08, hifcr = 0x0C;
inline constexpr std::uint32_t stream(int n) { return 0x10u + 0x18u * static_cast<std::uint32_t>(n); }
inline constexpr std::uint32_t scr = 0x00, sndtr = 0x04, spar = 0x08, sm0ar = 0x0C, sfcr = 0x14;  // within a stream
inline constexpr std::uint32_t cr_en = 1u << 0, cr_teie = 1u << 2, cr_tcie = 1u << 4, cr_dir_m2p = 1u << 6, cr_circ = 1u << 8, cr_minc = 1u << 10;
inline constexpr std::uint32_t cr_chsel(std::uint32_t channel) { return channel << 25; }
inline constexpr std::uint32_t cr_chsel_mask = 7u << 25;
inline constexpr std::uint32_t flag_fe = 1u << 0, flag_dme = 1u << 2, flag_te = 1u << 3, flag_ht = 1u << 4, flag_tc = 1u << 5;
inline constexpr std::uint32_t flags_all = flag_fe | flag_dme | flag_te | flag_ht | flag_tc;
// Stream n's flags: register (LISR or HISR, and its clear register) and shift.
inline constexpr std::uint32_t status_register(int n) { return n < 4 ? lisr : hisr; }
inline constexpr std::uint32_t clear_register(int n) { return n < 4 ? lifcr : hifcr; }
inline constexpr std::uint32_t flag_shift(int n) {
  constexpr std::uint32_t shifts[4] = {0, 6, 16, 22};
  return shifts[n % 4];
}
}  // namespace dma

// ARMv7-M NVIC, from ISER0: ICER0 is 0x80 above it.
namespace nvic {
inline constexpr std::uint32_t iser(int irq) { return 4u * static_cast<std::uint32_t>(irq / 32); }
inline constexpr std::uint32_t icer(int irq) { return 0x80u + 4u * static_cast<std::uint32_t>(irq / 32); }
inline constexpr std::uint32_t bit(int irq) { return 1u << (irq % 32); }
}  // namespace nvic

// §12.2 Table 61, the STM32F405/407 vector table: interrupt numbers the backends enable.
namespace irq {
inline constexpr int exti0 = 6, exti1 = 7, dma2_stream2 = 58, dma2_stream7 = 70, usart1 = 37;
}  // namespace irq

}  // namespace driftless::hal::mcu::stm32f4
