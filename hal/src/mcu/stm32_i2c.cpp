#include "driftless/hal/mcu/stm32_i2c.hpp"

#include <algorithm>

#include "driftless/hal/mcu/stm32f4_registers.hpp"

namespace driftless::hal::mcu {

namespace reg = stm32f4::i2c;

Stm32I2c::Stm32I2c(Registers& i2c, MonotonicClock& clock, std::uint32_t pclk1_hz, std::uint32_t bus_hz)
    : i2c_(i2c), clock_(clock), pclk1_hz_(pclk1_hz), bus_hz_(std::clamp<std::uint32_t>(bus_hz, 10'000, 400'000)) {
  configure();
}

void Stm32I2c::configure() {
  i2c_.write(reg::cr1, reg::cr1_swrst);
  i2c_.write(reg::cr1, 0);
  const std::uint32_t mhz = std::clamp<std::uint32_t>(pclk1_hz_ / 1'000'000, 2, 42);
  i2c_.write(reg::cr2, mhz & reg::cr2_freq_mask);
  // §27.6.8: standard mode T_high = T_low = CCR·T_pclk; fast mode (DUTY 0) T_low = 2·T_high.
  // TRISE: the maximum rise time (1000 ns, 300 ns) in PCLK periods, plus one.
  std::uint32_t ccr = 0;
  std::uint32_t trise = 0;
  if (bus_hz_ > 100'000) {
    ccr = reg::ccr_fast | std::max<std::uint32_t>(1, (pclk1_hz_ + 3 * bus_hz_ - 1) / (3 * bus_hz_));
    trise = mhz * 300 / 1000 + 1;
  } else {
    ccr = std::max<std::uint32_t>(4, (pclk1_hz_ + 2 * bus_hz_ - 1) / (2 * bus_hz_));
    trise = mhz + 1;
  }
  i2c_.write(reg::ccr, ccr);
  i2c_.write(reg::trise, trise);
  i2c_.write(reg::cr1, reg::cr1_pe);
}

Stm32I2c::Wait Stm32I2c::wait_sr1(std::uint32_t bits, TimeNs deadline) {
  for (;;) {
    const std::uint32_t sr1 = i2c_.read(reg::sr1);
    if ((sr1 & reg::sr1_af) != 0) return Wait::nack;
    if ((sr1 & (reg::sr1_berr | reg::sr1_arlo)) != 0) return Wait::bus_error;
    if ((sr1 & bits) != 0) return Wait::done;
    if (clock_.now() >= deadline) return Wait::timeout;
  }
}

Stm32I2c::Wait Stm32I2c::send_address(std::uint8_t address, bool read, TimeNs deadline) {
  // A read starts with ACK set: with POS (two bytes) it is what the first byte gets.
  const std::uint32_t cr1 = i2c_.read(reg::cr1) & ~(reg::cr1_pos | reg::cr1_stop);
  i2c_.write(reg::cr1, (read ? cr1 | reg::cr1_ack : cr1) | reg::cr1_start);
  if (const Wait w = wait_sr1(reg::sr1_sb, deadline); w != Wait::done) return w;
  // SB is cleared by this read of SR1 (just done) and the write of DR.
  i2c_.write(reg::dr, static_cast<std::uint32_t>(address << 1) | (read ? 1u : 0u));
  return wait_sr1(reg::sr1_addr, deadline);
}

void Stm32I2c::clear_addr() {
  // ADDR is cleared by reading SR1 and then SR2.
  static_cast<void>(i2c_.read(reg::sr1));
  static_cast<void>(i2c_.read(reg::sr2));
}

I2cStatus Stm32I2c::fail(Wait why, bool address_phase) {
  if (why == Wait::nack) {
    i2c_.write(reg::cr1, (i2c_.read(reg::cr1) & ~(reg::cr1_pos | reg::cr1_ack)) | reg::cr1_stop);
    i2c_.write(reg::sr1, ~reg::sr1_af & 0xFFFFu);  // the error flags clear by writing 0
    return address_phase ? I2cStatus::nack_address : I2cStatus::nack_data;
  }
  // Lost arbitration, a misplaced start or stop, or a bus that does not move: start afresh.
  configure();
  ++resets_;
  return why == Wait::timeout ? I2cStatus::timeout : I2cStatus::bus_error;
}

I2cStatus Stm32I2c::receive(std::span<std::uint8_t> rx, TimeNs deadline) {
  const std::size_t n = rx.size();
  const std::uint32_t cr1 = i2c_.read(reg::cr1) & ~(reg::cr1_pos | reg::cr1_stop | reg::cr1_start);
  if (n == 1) {
    i2c_.write(reg::cr1, cr1 & ~reg::cr1_ack);  // before ADDR is cleared: the one byte gets NACK
    clear_addr();
    i2c_.write(reg::cr1, (cr1 & ~reg::cr1_ack) | reg::cr1_stop);
    if (const Wait w = wait_sr1(reg::sr1_rxne, deadline); w != Wait::done) return fail(w, false);
    rx[0] = static_cast<std::uint8_t>(i2c_.read(reg::dr));
    return I2cStatus::ok;
  }
  if (n == 2) {
    // POS: the ACK bit now applies to the byte after the one being received, the second.
    i2c_.write(reg::cr1, (cr1 & ~reg::cr1_ack) | reg::cr1_pos);
    clear_addr();
    if (const Wait w = wait_sr1(reg::sr1_btf, deadline); w != Wait::done) return fail(w, false);
    i2c_.write(reg::cr1, (cr1 & ~reg::cr1_ack) | reg::cr1_pos | reg::cr1_stop);
    rx[0] = static_cast<std::uint8_t>(i2c_.read(reg::dr));
    rx[1] = static_cast<std::uint8_t>(i2c_.read(reg::dr));
    i2c_.write(reg::cr1, i2c_.read(reg::cr1) & ~reg::cr1_pos);
    return I2cStatus::ok;
  }
  i2c_.write(reg::cr1, cr1 | reg::cr1_ack);
  clear_addr();
  std::size_t i = 0;
  for (; i + 3 < n; ++i) {
    if (const Wait w = wait_sr1(reg::sr1_rxne, deadline); w != Wait::done) return fail(w, false);
    rx[i] = static_cast<std::uint8_t>(i2c_.read(reg::dr));
  }
  // Three left: byte n−2 in DR, n−1 in the shift register, the bus held until DR is read, so
  // clearing ACK now NACKs byte n and nothing after it is clocked.
  if (const Wait w = wait_sr1(reg::sr1_btf, deadline); w != Wait::done) return fail(w, false);
  i2c_.write(reg::cr1, cr1 & ~reg::cr1_ack);
  rx[i++] = static_cast<std::uint8_t>(i2c_.read(reg::dr));
  if (const Wait w = wait_sr1(reg::sr1_btf, deadline); w != Wait::done) return fail(w, false);
  i2c_.write(reg::cr1, (cr1 & ~reg::cr1_ack) | reg::cr1_stop);
  rx[i++] = static_cast<std::uint8_t>(i2c_.read(reg::dr));
  if (const Wait w = wait_sr1(reg::sr1_rxne, deadline); w != Wait::done) return fail(w, false);
  rx[i] = static_cast<std::uint8_t>(i2c_.read(reg::dr));
  return I2cStatus::ok;
}

I2cStatus Stm32I2c::transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  if (address > 0x7F || tx.size() > 0xFFFF || rx.size() > 0xFFFF) return I2cStatus::unsupported;
  // Two bytes' time per byte at the bus rate, and a millisecond for the bus to come free.
  const TimeNs per_byte = 2 * 9 * kNsPerSecond / bus_hz_;
  const TimeNs deadline = clock_.now() + 1'000'000 + per_byte * static_cast<TimeNs>(tx.size() + rx.size() + 2);
  // The previous transfer's STOP must be out and the bus free.
  while ((i2c_.read(reg::sr2) & reg::sr2_busy) != 0 || (i2c_.read(reg::cr1) & reg::cr1_stop) != 0) {
    if (clock_.now() >= deadline) return fail(Wait::timeout, true);
  }
  if (!tx.empty() || rx.empty()) {
    if (const Wait w = send_address(address, false, deadline); w != Wait::done) return fail(w, true);
    clear_addr();
    for (const std::uint8_t byte : tx) {
      if (const Wait w = wait_sr1(reg::sr1_txe, deadline); w != Wait::done) return fail(w, false);
      i2c_.write(reg::dr, byte);
    }
    if (!tx.empty()) {
      if (const Wait w = wait_sr1(reg::sr1_btf, deadline); w != Wait::done) return fail(w, false);
    }
    if (rx.empty()) {
      i2c_.write(reg::cr1, i2c_.read(reg::cr1) | reg::cr1_stop);
      return I2cStatus::ok;
    }
  }
  // A repeated start after the write, or the start of a read alone.
  if (const Wait w = send_address(address, true, deadline); w != Wait::done) return fail(w, true);
  return receive(rx, deadline);
}

}  // namespace driftless::hal::mcu
