#pragma once
// The Arm CMSDK APB UART (Cortex-M System Design Kit, DDI 0479): the serial port of the MPS2
// boards, and so of QEMU's mps2-an386, where the simulated-unit image streams MAVLink. One data
// register, a one-byte transmit holding register and a one-byte receive buffer, polled: the
// stream's bytes are written while the holding register is free, the rest waits for the next call.
#include <cstdint>

#include "driftless/hal/mcu/registers.hpp"
#include "driftless/hal/serial.hpp"

namespace driftless::hal::mcu {

namespace cmsdk_uart {
inline constexpr std::uint32_t data = 0x00;
inline constexpr std::uint32_t state = 0x04;
inline constexpr std::uint32_t ctrl = 0x08;
inline constexpr std::uint32_t intstatus = 0x0C;
inline constexpr std::uint32_t bauddiv = 0x10;
inline constexpr std::uint32_t state_tx_full = 1u << 0;
inline constexpr std::uint32_t state_rx_full = 1u << 1;
inline constexpr std::uint32_t state_tx_overrun = 1u << 2;
inline constexpr std::uint32_t state_rx_overrun = 1u << 3;
inline constexpr std::uint32_t ctrl_tx_enable = 1u << 0;
inline constexpr std::uint32_t ctrl_rx_enable = 1u << 1;
inline constexpr std::uint32_t min_bauddiv = 16;  // the peripheral's minimum
}  // namespace cmsdk_uart

class CmsdkUart final : public ByteStream {
 public:
  // Enables transmit and receive at `baud` from the APB clock `pclk_hz`.
  CmsdkUart(Registers& registers, std::uint32_t pclk_hz, std::uint32_t baud);

  StreamResult write(std::span<const std::uint8_t> bytes) override;
  StreamResult read(std::span<std::uint8_t> buffer) override;

  // Bytes that arrived while the receive buffer was still full: lost, counted, and cleared.
  std::uint32_t rx_overruns() const { return rx_overruns_; }

 private:
  Registers& registers_;
  std::uint32_t rx_overruns_ = 0;
};

}  // namespace driftless::hal::mcu
