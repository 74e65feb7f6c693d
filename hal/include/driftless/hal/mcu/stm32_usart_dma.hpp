#pragma once
// The laptop link on an STM32F4 USART with DMA both ways (RM0090 §10, §30): the loop's bytes are
// copied into a transmit ring and sent from it by a memory-to-peripheral DMA stream, one contiguous
// run at a time; the next run starts when the stream's transfer-complete interrupt comes (or at
// the next write, whichever is first). Received bytes land in a circular DMA ring the loop reads
// behind; the receive stream's transfer-complete interrupt counts its laps, so that bytes the
// stream wrote over before they were read are counted, never delivered as a stream. Nothing
// blocks: a full transmit ring takes fewer bytes (the superloop's queue keeps the rest).
#include <array>
#include <atomic>
#include <cstdint>

#include "driftless/hal/mcu/registers.hpp"
#include "driftless/hal/serial.hpp"

namespace driftless::hal::mcu {

struct UsartDmaPorts {
  Registers& usart;
  BusMasterRegisters& dma;
  Registers& nvic;
  std::uint32_t data_register_address;  // the USART's DR as the DMA sees it
};

// USART1 on DMA2: transmit stream 7, receive stream 2, both channel 4 (RM0090 Table 43).
struct UsartDmaStreams {
  int tx_stream = 7;
  int rx_stream = 2;
  std::uint32_t channel = 4;
  int tx_irq = 70;  // DMA2_Stream7
  int rx_irq = 58;  // DMA2_Stream2
};

class Stm32UsartDma final : public ByteStream {
 public:
  static constexpr std::uint32_t kTxRingBytes = 2048;
  // 11 ms of bytes at 921 600 baud: the loop reads it at every pass (5 ms at 200 Hz).
  static constexpr std::uint32_t kRxRingBytes = 1024;

  Stm32UsartDma(const UsartDmaPorts& ports, const UsartDmaStreams& streams, std::uint32_t pclk_hz, std::uint32_t baud);

  StreamResult write(std::span<const std::uint8_t> bytes) override;
  StreamResult read(std::span<std::uint8_t> buffer) override;

  // From the transmit and the receive stream's interrupt vectors.
  void on_tx_interrupt();
  void on_rx_interrupt();

  // The baud rate the divider gives (the request rounded to the peripheral clock).
  std::uint32_t actual_baud() const { return actual_baud_; }
  // Received bytes overwritten before the loop read them (the ring lapped, or the USART overran).
  std::uint32_t rx_overruns() const { return rx_overruns_; }
  // Framing, noise and parity errors the USART flagged on received bytes.
  std::uint32_t rx_line_errors() const { return rx_line_errors_; }
  // Transmit runs the DMA stream reported failed (their bytes are lost).
  std::uint32_t tx_errors() const { return tx_errors_; }

 private:
  std::uint32_t stream_flags(int stream);
  void clear_stream_flags(int stream, std::uint32_t flags);
  void service_tx();
  // Bytes the receive stream has written since start.
  std::uint64_t rx_bytes_arrived();
  void mask_tx_interrupt();
  void unmask_tx_interrupt();

  UsartDmaPorts ports_;
  UsartDmaStreams streams_;
  std::uint32_t actual_baud_ = 0;
  std::array<std::uint8_t, kTxRingBytes> tx_ring_{};
  std::uint32_t tx_head_ = 0;  // free-running indices, modulo the ring size
  std::uint32_t tx_tail_ = 0;
  std::uint32_t tx_in_flight_ = 0;
  std::array<std::uint8_t, kRxRingBytes> rx_ring_{};
  std::atomic<std::uint32_t> rx_laps_{0};  // counted by the receive interrupt
  std::uint64_t rx_delivered_ = 0;          // bytes read out since start
  std::uint32_t rx_overruns_ = 0;
  std::uint32_t rx_line_errors_ = 0;
  std::uint32_t tx_errors_ = 0;
};

}  // namespace driftless::hal::mcu
