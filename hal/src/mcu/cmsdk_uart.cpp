#include "driftless/hal/mcu/cmsdk_uart.hpp"

#include <algorithm>

namespace driftless::hal::mcu {

CmsdkUart::CmsdkUart(Registers& registers, std::uint32_t pclk_hz, std::uint32_t baud) : registers_(registers) {
  const std::uint32_t divider = baud > 0 ? pclk_hz / baud : 0;
  registers_.write(cmsdk_uart::ctrl, 0);
  registers_.write(cmsdk_uart::bauddiv, std::max(divider, cmsdk_uart::min_bauddiv));
  // Overrun flags are cleared by writing ones.
  registers_.write(cmsdk_uart::state, cmsdk_uart::state_tx_overrun | cmsdk_uart::state_rx_overrun);
  registers_.write(cmsdk_uart::ctrl, cmsdk_uart::ctrl_tx_enable | cmsdk_uart::ctrl_rx_enable);
}

StreamResult CmsdkUart::write(std::span<const std::uint8_t> bytes) {
  std::size_t written = 0;
  while (written < bytes.size() && (registers_.read(cmsdk_uart::state) & cmsdk_uart::state_tx_full) == 0) {
    registers_.write(cmsdk_uart::data, bytes[written]);
    ++written;
  }
  if (written == 0 && !bytes.empty()) return {StreamResult::Status::would_block, 0};
  return {StreamResult::Status::ok, written};
}

StreamResult CmsdkUart::read(std::span<std::uint8_t> buffer) {
  std::size_t count = 0;
  while (count < buffer.size()) {
    const std::uint32_t state = registers_.read(cmsdk_uart::state);
    if ((state & cmsdk_uart::state_rx_overrun) != 0) {
      ++rx_overruns_;
      registers_.write(cmsdk_uart::state, cmsdk_uart::state_rx_overrun);
    }
    if ((state & cmsdk_uart::state_rx_full) == 0) break;
    buffer[count++] = static_cast<std::uint8_t>(registers_.read(cmsdk_uart::data) & 0xFF);
  }
  if (count == 0 && !buffer.empty()) return {StreamResult::Status::would_block, 0};
  return {StreamResult::Status::ok, count};
}

}  // namespace driftless::hal::mcu
