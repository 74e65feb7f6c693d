// The CMSDK UART backend (the simulated-unit image's link on QEMU's mps2-an386) against a
// register-level model of the peripheral.
#include <gtest/gtest.h>

#include <array>
#include <numeric>
#include <vector>

#include "cmsdk_uart_model.hpp"

namespace driftless::test {
namespace {

using hal::StreamResult;
namespace reg = hal::mcu::cmsdk_uart;

TEST(McuCmsdkUart, SetsTheBaudDividerAndEnablesBothDirections) {
  CmsdkUartModel model;
  hal::mcu::CmsdkUart uart(model, 25'000'000, 921'600);
  EXPECT_EQ(model.bauddiv(), 27u);  // 25 MHz / 921 600 baud
  EXPECT_EQ(model.ctrl(), reg::ctrl_tx_enable | reg::ctrl_rx_enable);
  CmsdkUartModel slow_clock;
  hal::mcu::CmsdkUart clamped(slow_clock, 1'000'000, 921'600);
  EXPECT_EQ(slow_clock.bauddiv(), reg::min_bauddiv) << "the divider never goes below the peripheral's minimum";
}

TEST(McuCmsdkUart, WritesOnlyWhileTheHoldingRegisterIsFreeAndLosesNothing) {
  CmsdkUartModel model;
  hal::mcu::CmsdkUart uart(model, 25'000'000, 921'600);
  std::vector<std::uint8_t> frame(300);
  std::iota(frame.begin(), frame.end(), std::uint8_t{0});
  std::size_t offset = 0;
  while (offset < frame.size()) {
    const StreamResult r = uart.write(std::span(frame).subspan(offset));
    ASSERT_EQ(r.status, StreamResult::Status::ok);
    ASSERT_EQ(r.bytes, 1u) << "one byte fits the holding register; the rest waits";
    offset += r.bytes;
    const StreamResult blocked = uart.write(std::span(frame).subspan(offset));
    if (offset < frame.size()) {
      EXPECT_EQ(blocked.status, StreamResult::Status::would_block);
    }
    model.shift_out();
  }
  EXPECT_EQ(model.sent(), frame);
  EXPECT_EQ(model.writes_while_full(), 0u) << "the backend never writes over a held byte";
}

TEST(McuCmsdkUart, ReadsWhatArrivesAndCountsOverruns) {
  CmsdkUartModel model;
  hal::mcu::CmsdkUart uart(model, 25'000'000, 921'600);
  std::array<std::uint8_t, 8> buffer{};
  EXPECT_EQ(uart.read(buffer).status, StreamResult::Status::would_block);
  model.receive(0x42);
  StreamResult r = uart.read(buffer);
  ASSERT_EQ(r.status, StreamResult::Status::ok);
  ASSERT_EQ(r.bytes, 1u);
  EXPECT_EQ(buffer[0], 0x42);
  model.receive(0x01);
  model.receive(0x02);  // arrives while 0x01 waits: lost, flagged
  r = uart.read(buffer);
  ASSERT_EQ(r.bytes, 1u);
  EXPECT_EQ(buffer[0], 0x01);
  EXPECT_EQ(uart.rx_overruns(), 1u);
  EXPECT_EQ(model.read(reg::state) & reg::state_rx_overrun, 0u) << "the backend clears the flag it counted";
}

}  // namespace
}  // namespace driftless::test
