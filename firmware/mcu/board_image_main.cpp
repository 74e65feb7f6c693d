// driftless-m4f.elf: the unit's firmware on an STM32F405/407 board: the same superloop, drivers and
// float estimator as every other build, on the chip's own peripherals (hal/src/mcu/stm32_*):
//   I2C1 (PB6 SCL, PB7 SDA, 400 kHz): both MPU6050s (AD0 low 0x68, high 0x69) and the PCA9685 (0x40)
//   PB0, PB1 (EXTI0, EXTI1, rising): the MPU6050s' INT pins
//   TIM2, undivided (84 MHz): the clock
//   USART1 (PA9 TX, PA10 RX) with DMA2 streams 7 and 2: the MAVLink link at the configuration's baud
// The core runs at 168 MHz from an 8 MHz crystal (DRIFTLESS_BOARD_HSE_HZ; without one it stays on
// the 16 MHz internal oscillator, and the divider rounds the baud rate to what that allows). The
// configuration is the built-in one (firmware/include/driftless/firmware/unit_config.hpp); the
// calibration comes from the page in flash sector 1 (driftless-calibration-page writes it), and
// the stream's DRIFTLESS_STATUS.calibration_page says whether it was loaded or why it was refused
// (the unit then runs uncalibrated). Until its chips answer it says why in a STATUSTEXT every
// second. docs/mcu.md says how to wire, flash and receive.
#include <optional>
#include <string>

#include "driftless/firmware/calibration_page.hpp"
#include "driftless/firmware/superloop.hpp"
#include "driftless/hal/mcu/stm32_exti_input.hpp"
#include "driftless/hal/mcu/stm32_i2c.hpp"
#include "driftless/hal/mcu/stm32_timer_clock.hpp"
#include "driftless/hal/mcu/stm32_usart_dma.hpp"
#include "driftless/hal/mcu/stm32f4_registers.hpp"
#include "driftless/hal/mcu/stm32f4_system.hpp"
#include "mcu_runtime.hpp"

extern "C" {
extern const std::uint8_t __config_page_start[];
extern const std::uint8_t __config_page_size[];  // its address is the size (stm32f4_board.ld)
}

namespace {

using namespace driftless;
namespace f4 = hal::mcu::stm32f4;
using hal::mcu::MemoryMappedBusMaster;
using hal::mcu::MemoryMappedRegisters;

// What the interrupt vectors reach; null until the backend behind them is set up.
hal::mcu::Stm32ExtiInput* g_data_ready[2] = {nullptr, nullptr};
hal::mcu::Stm32UsartDma* g_link = nullptr;

// In static storage: the loop alone is some 75 KB, which no stack should hold.
std::optional<fw::Superloop> g_loop;

}  // namespace

extern "C" {
void EXTI0_IRQHandler() {
  if (g_data_ready[0] != nullptr) g_data_ready[0]->on_interrupt();
}
void EXTI1_IRQHandler() {
  if (g_data_ready[1] != nullptr) g_data_ready[1]->on_interrupt();
}
void DMA2_Stream2_IRQHandler() {
  if (g_link != nullptr) g_link->on_rx_interrupt();
}
void DMA2_Stream7_IRQHandler() {
  if (g_link != nullptr) g_link->on_tx_interrupt();
}
}

namespace driftless::mcu {

// A fault or an interrupt nothing enabled: start again from reset (SCB AIRCR.SYSRESETREQ); the
// stream's boot counter and the heartbeat's gap show the restart on the laptop.
void mcu_stop(const char* why) {
  static_cast<void>(why);
  asm volatile("dsb" ::: "memory");
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED0Cu) = 0x05FA0004u;
  asm volatile("dsb" ::: "memory");
  for (;;) {
  }
}

}  // namespace driftless::mcu

int main() {
  static MemoryMappedRegisters rcc(f4::base::rcc);
  static MemoryMappedRegisters flash(f4::base::flash);
  const f4::ClockTree clocks = f4::start_clock_tree(rcc, flash, DRIFTLESS_BOARD_HSE_HZ).value_or(f4::internal_clock_tree());
  f4::enable_board_peripherals(rcc);

  static MemoryMappedRegisters gpioa(f4::base::gpioa);
  static MemoryMappedRegisters gpiob(f4::base::gpiob);
  f4::set_alternate_function(gpiob, 6, 4, true);    // I2C1_SCL
  f4::set_alternate_function(gpiob, 7, 4, true);    // I2C1_SDA
  f4::set_alternate_function(gpioa, 9, 7, false);   // USART1_TX
  f4::set_alternate_function(gpioa, 10, 7, false);  // USART1_RX

  static MemoryMappedRegisters tim2(f4::base::tim2);
  static hal::mcu::Stm32TimerClock clock(tim2, clocks.timer1_hz);
  static MemoryMappedRegisters i2c1(f4::base::i2c1);
  static hal::mcu::Stm32I2c bus(i2c1, clock, clocks.pclk1_hz, 400'000);

  static MemoryMappedRegisters syscfg(f4::base::syscfg);
  static MemoryMappedRegisters exti(f4::base::exti);
  static MemoryMappedRegisters nvic(f4::base::nvic);
  const hal::mcu::ExtiRegisters lines{gpiob, syscfg, exti, nvic};
  static hal::mcu::Stm32ExtiInput data_ready1(lines, clock, {.port = 1, .pin = 0, .edge = hal::Edge::rising, .irq = f4::irq::exti0});
  static hal::mcu::Stm32ExtiInput data_ready2(lines, clock, {.port = 1, .pin = 1, .edge = hal::Edge::rising, .irq = f4::irq::exti1});
  g_data_ready[0] = &data_ready1;
  g_data_ready[1] = &data_ready2;

  fw::UnitConfig config;
  config.calibration.allow_uncalibrated = true;
  const fw::CalibrationPageState page = fw::apply_calibration_page(
      std::span<const std::uint8_t>(__config_page_start, reinterpret_cast<std::uintptr_t>(__config_page_size)), config.estimator);
  static MemoryMappedRegisters usart1(f4::base::usart1);
  static MemoryMappedBusMaster dma2(f4::base::dma2);
  static hal::mcu::Stm32UsartDma link({usart1, dma2, nvic, static_cast<std::uint32_t>(f4::base::usart1 + f4::usart::dr)}, {},
                                      clocks.pclk2_hz, static_cast<std::uint32_t>(config.link.baud));
  g_link = &link;

  const fw::Board board{.i2c = &bus, .clock = &clock, .data_ready = {&data_ready1, &data_ready2}, .link = &link};
  fw::Superloop& loop = g_loop.emplace(board, config);
  loop.set_calibration_page(page);
  // Sensors still powering up, or not wired: try again every second until they answer, and say on
  // the link what is missing (HEARTBEAT critical, DRIFTLESS_STATUS, the error as a STATUSTEXT).
  std::string error;
  while (!loop.start(error)) {
    loop.report_not_started(error);
    clock.sleep_until(clock.now() + hal::kNsPerSecond);
  }
  for (;;) loop.iterate();
}
