#pragma once
// A register-level model of the Arm CMSDK APB UART (DDI 0479 §4.3), as the MPS2 boards and QEMU's
// mps2-an386 have it: a one-byte transmit holding register that is full from the write of DATA
// until the shift register takes it, a one-byte receive buffer that overruns when a byte arrives
// while it is full, overrun flags cleared by writing ones to STATE, nothing sent or received while
// CTRL does not enable it, BAUDDIV below 16 refused as the peripheral does.
#include <cstdint>
#include <vector>

#include "driftless/hal/mcu/cmsdk_uart.hpp"

namespace driftless::test {

class CmsdkUartModel final : public hal::mcu::Registers {
 public:
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;

  // The line: the shift register sends the held byte (if any); a byte arrives from the far end.
  void shift_out();
  void receive(std::uint8_t byte);

  const std::vector<std::uint8_t>& sent() const { return sent_; }
  std::uint32_t bauddiv() const { return bauddiv_; }
  std::uint32_t ctrl() const { return ctrl_; }
  std::uint32_t writes_while_full() const { return writes_while_full_; }

 private:
  std::uint32_t ctrl_ = 0;
  std::uint32_t bauddiv_ = 0;
  bool tx_full_ = false;
  std::uint8_t tx_hold_ = 0;
  bool rx_full_ = false;
  std::uint8_t rx_byte_ = 0;
  bool tx_overrun_ = false;
  bool rx_overrun_ = false;
  std::uint32_t writes_while_full_ = 0;
  std::vector<std::uint8_t> sent_;
};

}  // namespace driftless::test
