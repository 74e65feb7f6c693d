#include "cmsdk_uart_model.hpp"

namespace driftless::test {

namespace reg = hal::mcu::cmsdk_uart;

std::uint32_t CmsdkUartModel::read(std::uint32_t offset) {
  switch (offset) {
    case reg::data: {
      const std::uint8_t byte = rx_byte_;
      rx_full_ = false;
      return byte;
    }
    case reg::state:
      return (tx_full_ ? reg::state_tx_full : 0u) | (rx_full_ ? reg::state_rx_full : 0u) |
             (tx_overrun_ ? reg::state_tx_overrun : 0u) | (rx_overrun_ ? reg::state_rx_overrun : 0u);
    case reg::ctrl: return ctrl_;
    case reg::bauddiv: return bauddiv_;
    default: return 0;
  }
}

void CmsdkUartModel::write(std::uint32_t offset, std::uint32_t value) {
  switch (offset) {
    case reg::data:
      if (tx_full_) {  // the held byte is kept, the new one lost
        tx_overrun_ = true;
        ++writes_while_full_;
        return;
      }
      tx_hold_ = static_cast<std::uint8_t>(value);
      tx_full_ = true;
      return;
    case reg::state:
      if ((value & reg::state_tx_overrun) != 0) tx_overrun_ = false;
      if ((value & reg::state_rx_overrun) != 0) rx_overrun_ = false;
      return;
    case reg::ctrl: ctrl_ = value; return;
    case reg::bauddiv:
      if (value >= reg::min_bauddiv) bauddiv_ = value;
      return;
    default: return;
  }
}

void CmsdkUartModel::shift_out() {
  if (!tx_full_ || (ctrl_ & reg::ctrl_tx_enable) == 0 || bauddiv_ == 0) return;
  sent_.push_back(tx_hold_);
  tx_full_ = false;
}

void CmsdkUartModel::receive(std::uint8_t byte) {
  if ((ctrl_ & reg::ctrl_rx_enable) == 0 || bauddiv_ == 0) return;
  if (rx_full_) {
    rx_overrun_ = true;
    return;
  }
  rx_byte_ = byte;
  rx_full_ = true;
}

}  // namespace driftless::test
