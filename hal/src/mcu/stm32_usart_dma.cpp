#include "driftless/hal/mcu/stm32_usart_dma.hpp"

#include <algorithm>
#include <atomic>

#include "driftless/hal/mcu/stm32f4_registers.hpp"

namespace driftless::hal::mcu {

namespace dma = stm32f4::dma;
namespace usart = stm32f4::usart;
namespace nvic = stm32f4::nvic;

static_assert((Stm32UsartDma::kTxRingBytes & (Stm32UsartDma::kTxRingBytes - 1)) == 0, "free-running indices need a power of two");

Stm32UsartDma::Stm32UsartDma(const UsartDmaPorts& ports, const UsartDmaStreams& streams, std::uint32_t pclk_hz, std::uint32_t baud)
    : ports_(ports), streams_(streams) {
  // Oversampling by 16: BRR holds f_PCLK / baud with four fraction bits (§30.3.4).
  const std::uint32_t divider = std::max<std::uint32_t>(16, baud > 0 ? (pclk_hz + baud / 2) / baud : 0xFFFF);
  actual_baud_ = pclk_hz / divider;
  ports_.usart.write(usart::cr1, 0);
  ports_.usart.write(usart::brr, std::min<std::uint32_t>(divider, 0xFFFF));
  ports_.usart.write(usart::cr2, 0);  // 8 data bits, 1 stop bit, no parity: MAVLink's framing
  ports_.usart.write(usart::cr3, usart::cr3_dmat | usart::cr3_dmar);
  ports_.usart.write(usart::cr1, usart::cr1_ue | usart::cr1_te | usart::cr1_re);

  const std::uint32_t tx = dma::stream(streams_.tx_stream);
  const std::uint32_t rx = dma::stream(streams_.rx_stream);
  for (const std::uint32_t s : {tx, rx}) {
    ports_.dma.write(s + dma::scr, 0);
    // A stream is configurable only once EN reads back 0 (§10.3.17).
    while ((ports_.dma.read(s + dma::scr) & dma::cr_en) != 0) {
    }
    ports_.dma.write(s + dma::spar, ports_.data_register_address);
    ports_.dma.write(s + dma::sfcr, 0);  // direct mode
  }
  clear_stream_flags(streams_.tx_stream, dma::flags_all);
  clear_stream_flags(streams_.rx_stream, dma::flags_all);
  ports_.dma.write(tx + dma::scr, dma::cr_chsel(streams_.channel) | dma::cr_minc | dma::cr_dir_m2p | dma::cr_tcie | dma::cr_teie);
  ports_.dma.write(rx + dma::sm0ar, ports_.dma.bus_address(rx_ring_.data()));
  ports_.dma.write(rx + dma::sndtr, kRxRingBytes);
  ports_.dma.write(rx + dma::scr, dma::cr_chsel(streams_.channel) | dma::cr_minc | dma::cr_circ | dma::cr_tcie | dma::cr_en);
  ports_.nvic.write(nvic::iser(streams_.tx_irq), nvic::bit(streams_.tx_irq));
  ports_.nvic.write(nvic::iser(streams_.rx_irq), nvic::bit(streams_.rx_irq));
}

std::uint32_t Stm32UsartDma::stream_flags(int stream) {
  return (ports_.dma.read(dma::status_register(stream)) >> dma::flag_shift(stream)) & dma::flags_all;
}

void Stm32UsartDma::clear_stream_flags(int stream, std::uint32_t flags) {
  ports_.dma.write(dma::clear_register(stream), flags << dma::flag_shift(stream));
}

void Stm32UsartDma::mask_tx_interrupt() {
  ports_.nvic.write(nvic::icer(streams_.tx_irq), nvic::bit(streams_.tx_irq));
  // The ring is shared with the interrupt: no access may move across the mask.
  std::atomic_thread_fence(std::memory_order_seq_cst);
}

void Stm32UsartDma::unmask_tx_interrupt() {
  std::atomic_thread_fence(std::memory_order_seq_cst);
  ports_.nvic.write(nvic::iser(streams_.tx_irq), nvic::bit(streams_.tx_irq));
}

void Stm32UsartDma::service_tx() {
  const std::uint32_t tx = dma::stream(streams_.tx_stream);
  if (tx_in_flight_ > 0) {
    const std::uint32_t flags = stream_flags(streams_.tx_stream);
    if ((flags & dma::flag_te) != 0) {
      ++tx_errors_;
    } else if ((flags & dma::flag_tc) == 0) {
      return;  // still sending
    }
    clear_stream_flags(streams_.tx_stream, dma::flags_all);
    tx_tail_ += tx_in_flight_;
    tx_in_flight_ = 0;
  }
  const std::uint32_t queued = tx_head_ - tx_tail_;
  if (queued == 0) return;
  const std::uint32_t start = tx_tail_ % kTxRingBytes;
  const std::uint32_t run = std::min(queued, kTxRingBytes - start);
  // The bytes must be in memory before the stream reads them.
  std::atomic_thread_fence(std::memory_order_seq_cst);
  ports_.dma.write(tx + dma::sm0ar, ports_.dma.bus_address(tx_ring_.data() + start));
  ports_.dma.write(tx + dma::sndtr, run);
  ports_.dma.write(tx + dma::scr, ports_.dma.read(tx + dma::scr) | dma::cr_en);
  tx_in_flight_ = run;
}

StreamResult Stm32UsartDma::write(std::span<const std::uint8_t> bytes) {
  mask_tx_interrupt();
  service_tx();
  const std::uint32_t free = kTxRingBytes - (tx_head_ - tx_tail_);
  const auto count = static_cast<std::uint32_t>(std::min<std::size_t>(free, bytes.size()));
  for (std::uint32_t i = 0; i < count; ++i) tx_ring_[(tx_head_ + i) % kTxRingBytes] = bytes[i];
  tx_head_ += count;
  service_tx();
  unmask_tx_interrupt();
  if (count == 0 && !bytes.empty()) return {StreamResult::Status::would_block, 0};
  return {StreamResult::Status::ok, count};
}

void Stm32UsartDma::on_tx_interrupt() { service_tx(); }

void Stm32UsartDma::on_rx_interrupt() {
  if ((stream_flags(streams_.rx_stream) & dma::flag_tc) == 0) return;
  clear_stream_flags(streams_.rx_stream, dma::flag_tc);
  rx_laps_.fetch_add(1, std::memory_order_release);
}

std::uint64_t Stm32UsartDma::rx_bytes_arrived() {
  const std::uint32_t rx = dma::stream(streams_.rx_stream);
  for (;;) {
    const std::uint32_t laps = rx_laps_.load(std::memory_order_acquire);
    const std::uint32_t remaining = ports_.dma.read(rx + dma::sndtr);
    const bool wrap_pending = (stream_flags(streams_.rx_stream) & dma::flag_tc) != 0;
    if (rx_laps_.load(std::memory_order_acquire) != laps) continue;  // the interrupt came in between: again
    // A wrap whose interrupt has not run yet: if the stream is now in the ring's first half it
    // wrapped before the NDTR read; in the second half the read came before the wrap (the other
    // way round would take half a ring of bytes with the interrupt held off). NDTR reads 0 only
    // at the very end of a lap: position kRxRingBytes, before its wrap.
    const std::uint32_t position = remaining > kRxRingBytes ? 0 : kRxRingBytes - remaining;
    const std::uint64_t wraps = laps + (wrap_pending && position < kRxRingBytes / 2 ? 1u : 0u);
    return wraps * kRxRingBytes + position;
  }
}

StreamResult Stm32UsartDma::read(std::span<std::uint8_t> buffer) {
  const std::uint32_t status = ports_.usart.read(usart::sr);
  if ((status & usart::sr_ore) != 0) ++rx_overruns_;
  if ((status & (usart::sr_fe | usart::sr_nf | usart::sr_pe)) != 0) ++rx_line_errors_;
  const std::uint64_t arrived = rx_bytes_arrived();
  if (arrived - rx_delivered_ > kRxRingBytes) {
    // The stream went round over bytes not yet read: what is in the ring mixes two laps.
    ++rx_overruns_;
    rx_delivered_ = arrived;
  }
  const auto count = static_cast<std::size_t>(std::min<std::uint64_t>(arrived - rx_delivered_, buffer.size()));
  for (std::size_t i = 0; i < count; ++i) buffer[i] = rx_ring_[(rx_delivered_ + i) % kRxRingBytes];
  rx_delivered_ += count;
  if (count == 0 && !buffer.empty()) return {StreamResult::Status::would_block, 0};
  return {StreamResult::Status::ok, count};
}

}  // namespace driftless::hal::mcu
