// The STM32F4 backends of the board image (hal/src/mcu/stm32_*) against register-level models of
// the peripherals (stm32_models.hpp).
#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <numeric>
#include <vector>

#include "driftless/hal/mcu/stm32_exti_input.hpp"
#include "driftless/hal/mcu/stm32_i2c.hpp"
#include "driftless/hal/mcu/stm32_timer_clock.hpp"
#include "driftless/hal/mcu/stm32_usart_dma.hpp"
#include "driftless/hal/mcu/stm32f4_system.hpp"
#include "stm32_models.hpp"

namespace driftless::test {
namespace {

namespace reg = hal::mcu::stm32f4;
using hal::StreamResult;
using hal::TimeNs;

constexpr std::uint32_t kTimerHz = 84'000'000;  // TIM2 on APB1 ×2 at 168 MHz

// --- bringing the chip up ------------------------------------------------------------------------

TEST(McuStm32System, RunsTheCoreAt168MHzFromAn8MHzCrystal) {
  RccModel rcc;
  RegisterFile flash;
  const std::optional<reg::ClockTree> tree = reg::start_clock_tree(rcc, flash, 8'000'000);
  ASSERT_TRUE(tree.has_value());
  EXPECT_EQ(tree->sysclk_hz, 168'000'000u);
  EXPECT_EQ(tree->pclk1_hz, 42'000'000u);
  EXPECT_EQ(tree->pclk2_hz, 84'000'000u);
  EXPECT_EQ(tree->timer1_hz, 84'000'000u);
  const std::uint32_t pll = rcc.registers.at(reg::rcc::pllcfgr);
  EXPECT_EQ(pll & 0x3Fu, 8u) << "M: 1 MHz into the VCO";
  EXPECT_EQ((pll >> 6) & 0x1FFu, 336u) << "N: a 336 MHz VCO";
  EXPECT_EQ((pll >> 16) & 3u, 0u) << "P = 2: 168 MHz";
  EXPECT_EQ((pll >> 24) & 0xFu, 7u) << "Q = 7: 48 MHz for USB";
  EXPECT_NE(pll & reg::rcc::pllcfgr_src_hse, 0u);
  EXPECT_EQ(flash.at(reg::flash::acr) & reg::flash::acr_latency_mask, 5u);
  EXPECT_EQ(rcc.registers.at(reg::rcc::cfgr) & reg::rcc::cfgr_sw_mask, reg::rcc::cfgr_sw_pll);
  EXPECT_EQ(rcc.registers.at(reg::rcc::cfgr) & (7u << 10), reg::rcc::cfgr_ppre1_div4);
  EXPECT_EQ(rcc.registers.at(reg::rcc::cfgr) & (7u << 13), reg::rcc::cfgr_ppre2_div2);
}

TEST(McuStm32System, StaysOnTheInternalOscillatorWithoutACrystal) {
  RccModel rcc;
  rcc.crystal_present = false;
  RegisterFile flash;
  EXPECT_FALSE(reg::start_clock_tree(rcc, flash, 8'000'000, 1000).has_value());
  EXPECT_EQ(rcc.registers.at(reg::rcc::cfgr) & reg::rcc::cfgr_sw_mask, 0u) << "the system clock was not switched";
  EXPECT_EQ(rcc.registers.at(reg::rcc::cr) & reg::rcc::cr_hseon, 0u);
  EXPECT_FALSE(reg::start_clock_tree(rcc, flash, 8'500'000).has_value()) << "not a whole number of MHz";
}

TEST(McuStm32System, EnablesThePeripheralsAndSetsTheI2cPinsOpenDrain) {
  RccModel rcc;
  reg::enable_board_peripherals(rcc);
  EXPECT_EQ(rcc.registers.at(reg::rcc::ahb1enr), reg::rcc::ahb1_gpioa | reg::rcc::ahb1_gpiob | reg::rcc::ahb1_dma2);
  EXPECT_EQ(rcc.registers.at(reg::rcc::apb1enr), reg::rcc::apb1_tim2 | reg::rcc::apb1_i2c1);
  EXPECT_EQ(rcc.registers.at(reg::rcc::apb2enr), reg::rcc::apb2_usart1 | reg::rcc::apb2_syscfg);
  RegisterFile gpiob;
  reg::set_alternate_function(gpiob, 7, 4, true);
  reg::set_alternate_function(gpiob, 10, 7, false);
  EXPECT_EQ(gpiob.at(reg::gpio::afrl), 4u << 28);
  EXPECT_EQ(gpiob.at(reg::gpio::afrh), 7u << 8);
  EXPECT_EQ(gpiob.at(reg::gpio::otyper), 1u << 7);
  EXPECT_EQ(gpiob.at(reg::gpio::moder), (2u << 14) | (2u << 20));
  EXPECT_EQ(gpiob.at(reg::gpio::pupdr), 1u << 14);
}

// --- the clock ----------------------------------------------------------------------------------

TEST(McuStm32TimerClock, CountsTheUndividedTimerFromZeroInNanoseconds) {
  TimerModel timer(84);  // each read of CNT: 1 µs later
  hal::mcu::Stm32TimerClock clock(timer, kTimerHz);
  EXPECT_TRUE(timer.running());
  EXPECT_EQ(timer.prescaler_in_use(), 0u) << "the prescaler is buffered: it needs the update event";
  EXPECT_EQ(timer.auto_reload(), 0xFFFF'FFFFu);
  const TimeNs first = clock.now();
  EXPECT_EQ(first, 1'000) << "the counter started from 0, not from what it held";
  timer.advance(84'000'000 - 84);
  EXPECT_EQ(clock.now(), 1'000'000'000 + 1'000);
}

TEST(McuStm32TimerClock, ExtendsTheCounterAcrossEveryWrap) {
  TimerModel timer(1);
  hal::mcu::Stm32TimerClock clock(timer, kTimerHz);
  TimeNs before = clock.now();
  std::uint64_t ticks = 1;
  // Ten wraps in steps of 40 s (below the 51 s period): the time only grows, by exactly the ticks.
  for (int i = 0; i < 13; ++i) {
    timer.advance(40ull * kTimerHz);
    ticks += 40ull * kTimerHz + 1;
    const TimeNs now = clock.now();
    EXPECT_GT(now, before);
    EXPECT_EQ(now, static_cast<TimeNs>(ticks / kTimerHz) * hal::kNsPerSecond +
                       static_cast<TimeNs>((ticks % kTimerHz) * hal::kNsPerSecond / kTimerHz));
    before = now;
  }
}

TEST(McuStm32TimerClock, PlacesACounterStampFromJustBeforeOrAfterTheLatestReading) {
  TimerModel timer(1);
  hal::mcu::Stm32TimerClock clock(timer, kTimerHz);
  timer.set_count(0xFFFF'FF00u);  // just before a wrap
  const TimeNs now = clock.now();
  const std::uint32_t count = timer.count();
  EXPECT_EQ(clock.at_count(count - 840), now - 10'000) << "a stamp 10 µs before";
  EXPECT_EQ(clock.at_count(count + 8400), now + 100'000) << "a stamp 100 µs after, past the wrap";
}

TEST(McuStm32TimerClock, SleepsUntilTheDeadlineAndNoLonger) {
  TimerModel timer(84);
  hal::mcu::Stm32TimerClock clock(timer, kTimerHz);
  const TimeNs deadline = clock.now() + 5'000'000;
  clock.sleep_until(deadline);
  const TimeNs woke = clock.now();
  EXPECT_GE(woke, deadline);
  EXPECT_LE(woke, deadline + 3'000);
}

// --- the data-ready line ------------------------------------------------------------------------

struct ExtiRig {
  TimerModel timer{84};
  hal::mcu::Stm32TimerClock clock{timer, kTimerHz};
  ExtiModel model;
  hal::mcu::ExtiRegisters registers{model.gpio, model.syscfg, model.exti, model.nvic};
};

TEST(McuStm32ExtiInput, RoutesThePinToItsLineAndEnablesTheChosenEdge) {
  ExtiRig rig;
  rig.model.gpio.write(reg::gpio::moder, 0xFFFF'FFFFu);  // every pin analog (the reset state of most)
  hal::mcu::Stm32ExtiInput line(rig.registers, rig.clock, {.port = 1, .pin = 1, .edge = hal::Edge::rising, .irq = 7});
  EXPECT_EQ(rig.model.gpio.at(reg::gpio::moder), 0xFFFF'FFF3u) << "PB1 an input, the others untouched";
  EXPECT_EQ((rig.model.gpio.at(reg::gpio::pupdr) >> 2) & 3u, reg::gpio::pull_up);
  EXPECT_EQ((rig.model.syscfg.at(reg::syscfg::exticr1) >> 4) & 0xFu, 1u) << "EXTI1 from port B";
  EXPECT_EQ(rig.model.exti.rtsr, 1u << 1);
  EXPECT_EQ(rig.model.exti.ftsr, 0u);
  EXPECT_EQ(rig.model.exti.imr, 1u << 1);
  EXPECT_TRUE(rig.model.nvic.enabled(7));
}

TEST(McuStm32ExtiInput, DeliversEachEdgeStampedWhenTheInterruptTookIt) {
  ExtiRig rig;
  hal::mcu::Stm32ExtiInput line(rig.registers, rig.clock, {.port = 1, .pin = 0, .edge = hal::Edge::rising, .irq = 6});
  std::vector<TimeNs> expected;
  for (int k = 0; k < 3; ++k) {
    rig.timer.advance(84 * 5000);  // 5 ms
    rig.model.drive(1, 0, true);
    ASSERT_TRUE(rig.model.interrupt_pending(0, 6));
    expected.push_back(rig.clock.at_count(rig.timer.count() + 84));  // the handler's read of CNT, 1 µs on
    line.on_interrupt();
    EXPECT_FALSE(rig.model.interrupt_pending(0, 6)) << "the handler clears the pending bit";
    rig.model.drive(1, 0, false);
    EXPECT_FALSE(rig.model.interrupt_pending(0, 6)) << "a falling edge is not selected";
  }
  EXPECT_TRUE(line.level() == false);
  for (int k = 0; k < 3; ++k) {
    hal::EdgeEvent event{};
    ASSERT_EQ(line.wait_edge(1'000'000, event), hal::EdgeWait::edge);
    EXPECT_EQ(event.timestamp, expected[static_cast<std::size_t>(k)]);
    EXPECT_EQ(event.edge, hal::Edge::rising);
  }
  hal::EdgeEvent event{};
  const TimeNs start = rig.clock.now();
  EXPECT_EQ(line.wait_edge(2'000'000, event), hal::EdgeWait::timeout);
  EXPECT_GE(rig.clock.now() - start, 2'000'000);
  EXPECT_EQ(line.edges_lost(), 0u);
}

TEST(McuStm32ExtiInput, IgnoresAnotherLineOnASharedVectorAndCountsEdgesBeyondItsQueue) {
  ExtiRig rig;
  hal::mcu::Stm32ExtiInput line(rig.registers, rig.clock, {.port = 0, .pin = 5, .edge = hal::Edge::falling, .irq = 23});
  rig.model.exti.pr = 1u << 6;  // EXTI6 shares EXTI9_5's vector
  line.on_interrupt();
  hal::EdgeEvent event{};
  EXPECT_EQ(line.wait_edge(0, event), hal::EdgeWait::timeout);
  EXPECT_EQ(rig.model.exti.pr, 1u << 6) << "another line's flag is its own handler's to clear";
  rig.model.exti.pr = 0;
  rig.model.drive(0, 5, true);
  for (int k = 0; k < 20; ++k) {
    rig.model.drive(0, 5, false);
    line.on_interrupt();
    rig.model.drive(0, 5, true);
  }
  EXPECT_EQ(line.edges_lost(), 4u) << "16 queued, the 4 beyond counted";
  int delivered = 0;
  while (line.wait_edge(0, event) == hal::EdgeWait::edge) ++delivered;
  EXPECT_EQ(delivered, 16);
  EXPECT_EQ(event.edge, hal::Edge::falling);
}

// --- the link -----------------------------------------------------------------------------------

struct LinkRig {
  UsartDmaModel model;
  hal::mcu::UsartDmaPorts ports{model.usart, model.dma, model.nvic, UsartDmaModel::kDataRegisterAddress};
  hal::mcu::Stm32UsartDma link{ports, {}, 84'000'000, 921'600};
};

TEST(McuStm32UsartDma, SetsTheDividerTheFramingAndBothStreams) {
  LinkRig rig;
  EXPECT_EQ(rig.model.usart.brr, 91u) << "84 MHz / 921 600 baud, rounded";
  EXPECT_EQ(rig.link.actual_baud(), 923'076u);
  EXPECT_EQ(rig.model.usart.cr1, reg::usart::cr1_ue | reg::usart::cr1_te | reg::usart::cr1_re);
  EXPECT_EQ(rig.model.usart.cr3, reg::usart::cr3_dmat | reg::usart::cr3_dmar);
  const auto& tx = rig.model.dma.streams[7];
  const auto& rx = rig.model.dma.streams[2];
  EXPECT_EQ(tx.cr & reg::dma::cr_chsel_mask, reg::dma::cr_chsel(4));
  EXPECT_EQ(rx.cr & reg::dma::cr_chsel_mask, reg::dma::cr_chsel(4));
  EXPECT_NE(rx.cr & reg::dma::cr_circ, 0u);
  EXPECT_NE(rx.cr & reg::dma::cr_en, 0u);
  EXPECT_EQ(rx.ndtr, hal::mcu::Stm32UsartDma::kRxRingBytes);
  EXPECT_TRUE(rig.model.nvic.enabled(70));
  EXPECT_EQ(rig.model.dma.configured_while_enabled, 0u);
}

TEST(McuStm32UsartDma, SendsEveryByteInOrderAcrossTheRingsWrapWithoutBlocking) {
  LinkRig rig;
  std::vector<std::uint8_t> stream(10'000);
  std::iota(stream.begin(), stream.end(), std::uint8_t{7});
  std::size_t offset = 0;
  int would_block = 0;
  int interrupts = 0;
  while (rig.model.sent().size() < stream.size()) {
    if (offset < stream.size()) {
      // The loop offers up to one frame's worth at a time, as the superloop's queue does.
      const std::size_t chunk = std::min<std::size_t>(263, stream.size() - offset);
      const StreamResult r = rig.link.write(std::span(stream).subspan(offset, chunk));
      if (r.status == StreamResult::Status::would_block) ++would_block;
      else ASSERT_EQ(r.status, StreamResult::Status::ok);
      offset += r.bytes;
    }
    for (int byte_time = 0; byte_time < 40; ++byte_time) {
      rig.model.step();
      if (rig.model.interrupt_pending(7, 70)) {
        ++interrupts;
        rig.link.on_tx_interrupt();
        ASSERT_FALSE(rig.model.interrupt_pending(7, 70)) << "the handler clears its flag";
      }
    }
  }
  EXPECT_EQ(rig.model.sent(), stream);
  EXPECT_GT(would_block, 0) << "the ring filled on the way: writes took fewer bytes, none were lost";
  EXPECT_GT(interrupts, 4) << "runs were chained from the transfer-complete interrupt";
  EXPECT_EQ(rig.model.dma.configured_while_enabled, 0u) << "no stream register written while the stream ran";
  EXPECT_EQ(rig.link.tx_errors(), 0u);
}

TEST(McuStm32UsartDma, ReceivesInOrderAndCountsWhatTheRingOverwrote) {
  LinkRig rig;
  EXPECT_TRUE(rig.model.nvic.enabled(58)) << "the receive stream's laps are counted by its interrupt";
  const auto receive = [&](std::uint8_t byte) {
    rig.model.receive(byte);
    if (rig.model.interrupt_pending(2, 58)) rig.link.on_rx_interrupt();
  };
  std::array<std::uint8_t, 64> buffer{};
  EXPECT_EQ(rig.link.read(buffer).status, StreamResult::Status::would_block);
  std::vector<std::uint8_t> received;
  const auto read_all = [&] {
    std::size_t count = 0;
    for (StreamResult r = rig.link.read(buffer); r.status == StreamResult::Status::ok; r = rig.link.read(buffer)) {
      received.insert(received.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(r.bytes));
      count += r.bytes;
    }
    return count;
  };
  for (int k = 0; k < 5000; ++k) {
    receive(static_cast<std::uint8_t>(k * 7));
    if (k % 700 == 699) read_all();  // 700 bytes between reads: within one ring
  }
  read_all();
  ASSERT_EQ(received.size(), 5000u);
  for (std::size_t k = 0; k < received.size(); ++k) ASSERT_EQ(received[k], static_cast<std::uint8_t>(k * 7)) << k;
  EXPECT_EQ(rig.link.rx_overruns(), 0u);

  // A wrap whose interrupt has not run yet when the loop reads: counted all the same.
  for (std::uint32_t k = 0; k < hal::mcu::Stm32UsartDma::kRxRingBytes - 5000 % hal::mcu::Stm32UsartDma::kRxRingBytes + 10; ++k)
    rig.model.receive(0x11);
  EXPECT_EQ(read_all(), hal::mcu::Stm32UsartDma::kRxRingBytes - 5000 % hal::mcu::Stm32UsartDma::kRxRingBytes + 10);
  if (rig.model.interrupt_pending(2, 58)) rig.link.on_rx_interrupt();
  EXPECT_EQ(rig.link.rx_overruns(), 0u);

  // 1.6 rings' worth unread: the stream went round over bytes never read. Counted, and what the
  // ring holds (two laps mixed) is not delivered as a stream.
  for (std::uint32_t k = 0; k < hal::mcu::Stm32UsartDma::kRxRingBytes * 8 / 5; ++k) receive(0xAA);
  EXPECT_EQ(read_all(), 0u);
  EXPECT_EQ(rig.link.rx_overruns(), 1u);
  receive(0x42);
  EXPECT_EQ(read_all(), 1u);
  EXPECT_EQ(received.back(), 0x42) << "after an overrun the stream goes on from the next byte";
}

TEST(McuStm32UsartDma, CountsLineErrorsTheUsartFlags) {
  LinkRig rig;
  rig.model.usart.sr |= reg::usart::sr_fe;
  std::array<std::uint8_t, 8> buffer{};
  rig.link.read(buffer);
  EXPECT_EQ(rig.link.rx_line_errors(), 1u);
}

// --- the I2C bus --------------------------------------------------------------------------------

struct I2cRig {
  TimerModel timer{84};
  hal::mcu::Stm32TimerClock clock{timer, kTimerHz};
  I2cModel model;
  hal::mcu::Stm32I2c bus{model, clock, 42'000'000, 400'000};
  I2cRig() {
    for (int r = 0; r < 256; ++r) model.target_registers[r] = static_cast<std::uint8_t>(r ^ 0x5A);
  }
};

TEST(McuStm32I2c, SetsFastModeTimingFromTheApbClock) {
  I2cRig rig;
  EXPECT_EQ(rig.model.cr2() & reg::i2c::cr2_freq_mask, 42u);
  EXPECT_EQ(rig.model.ccr(), reg::i2c::ccr_fast | 35u) << "42 MHz / (3 × 400 kHz)";
  EXPECT_EQ(rig.model.trise(), 13u) << "300 ns at 42 MHz, plus one";
  EXPECT_NE(rig.model.cr1() & reg::i2c::cr1_pe, 0u);
  I2cModel standard;
  hal::mcu::Stm32I2c slow(standard, rig.clock, 42'000'000, 100'000);
  EXPECT_EQ(standard.ccr(), 210u);
  EXPECT_EQ(standard.trise(), 43u);
}

TEST(McuStm32I2c, WritesARegister) {
  I2cRig rig;
  ASSERT_EQ(hal::write_register(rig.bus, 0x68, 0x6B, 0x01), hal::I2cStatus::ok);
  EXPECT_EQ(rig.model.target_registers[0x6B], 0x01);
  EXPECT_EQ(rig.model.stops, 1u);
}

// Every length the three reception sequences cover: the bytes are the device's, and the device is
// clocked for exactly as many as were asked (a FIFO register read one byte too far loses data).
TEST(McuStm32I2c, ReadsExactlyTheBytesAskedForAtEveryLength) {
  for (const std::size_t n : {1u, 2u, 3u, 4u, 14u, 200u}) {
    I2cRig rig;
    std::vector<std::uint8_t> out(n);
    ASSERT_EQ(hal::read_registers(rig.bus, 0x68, 0x3B, out), hal::I2cStatus::ok) << n << " bytes";
    for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(out[k], static_cast<std::uint8_t>(((0x3B + k) & 0xFF) ^ 0x5A)) << n << " bytes, byte " << k;
    EXPECT_EQ(rig.model.bytes_clocked_from_target, n) << n << " bytes";
    EXPECT_EQ(rig.model.stops, 1u);
    EXPECT_EQ(rig.model.cr1() & reg::i2c::cr1_pos, 0u) << "POS is left clear for the next transfer";
    // And the next transfer works from there.
    std::uint8_t who = 0;
    ASSERT_EQ(hal::read_register(rig.bus, 0x68, 0x75, who), hal::I2cStatus::ok);
    EXPECT_EQ(who, 0x75 ^ 0x5A);
  }
}

TEST(McuStm32I2c, ReportsAnAbsentDeviceAndARefusedByte) {
  I2cRig rig;
  std::uint8_t value = 0;
  EXPECT_EQ(hal::read_register(rig.bus, 0x69, 0x75, value), hal::I2cStatus::nack_address);
  EXPECT_EQ(rig.model.stops, 1u) << "a NACKed address still ends with a STOP";
  rig.model.nack_data_after_first = true;
  EXPECT_EQ(hal::write_register(rig.bus, 0x68, 0x6B, 0x00), hal::I2cStatus::nack_data);
  rig.model.nack_data_after_first = false;
  EXPECT_EQ(hal::read_register(rig.bus, 0x68, 0x75, value), hal::I2cStatus::ok) << "the bus is usable after both";
  EXPECT_EQ(rig.bus.resets(), 0u);
}

TEST(McuStm32I2c, TimesOutOnABusHeldLowAndResetsThePeripheral) {
  I2cRig rig;
  const std::uint32_t resets_before = rig.model.resets();
  rig.model.hold_bus_busy = true;
  std::uint8_t value = 0;
  const TimeNs start = rig.clock.now();
  EXPECT_EQ(hal::read_register(rig.bus, 0x68, 0x75, value), hal::I2cStatus::timeout);
  EXPECT_LT(rig.clock.now() - start, 5'000'000) << "within the transfer's deadline, not for ever";
  EXPECT_EQ(rig.bus.resets(), 1u);
  EXPECT_EQ(rig.model.resets(), resets_before + 1) << "SWRST";
  EXPECT_NE(rig.model.ccr(), 0u) << "and set up again after it";
  rig.model.hold_bus_busy = false;
  EXPECT_EQ(hal::read_register(rig.bus, 0x68, 0x75, value), hal::I2cStatus::ok);
}

TEST(McuStm32I2c, ReportsLostArbitrationAsABusError) {
  I2cRig rig;
  rig.model.lose_arbitration = true;
  std::uint8_t value = 0;
  EXPECT_EQ(hal::read_register(rig.bus, 0x68, 0x75, value), hal::I2cStatus::bus_error);
  EXPECT_EQ(hal::read_register(rig.bus, 0x68, 0x75, value), hal::I2cStatus::ok);
}

}  // namespace
}  // namespace driftless::test
