#include "stm32_models.hpp"

#include <stdexcept>

namespace driftless::test {

namespace reg = hal::mcu::stm32f4;

// --- RccModel -----------------------------------------------------------------------------------

std::uint32_t RccModel::read(std::uint32_t offset) {
  std::uint32_t value = registers.read(offset);
  if (offset == reg::rcc::cr) {
    value &= ~(reg::rcc::cr_hserdy | reg::rcc::cr_pllrdy);
    const bool hse = crystal_present && (value & reg::rcc::cr_hseon) != 0;
    if (hse) value |= reg::rcc::cr_hserdy;
    const bool pll_source_ok = (registers.at(reg::rcc::pllcfgr) & reg::rcc::pllcfgr_src_hse) == 0 || hse;
    if ((value & reg::rcc::cr_pllon) != 0 && pll_source_ok) value |= reg::rcc::cr_pllrdy;
  }
  if (offset == reg::rcc::cfgr) value = (value & ~reg::rcc::cfgr_sws_mask) | ((value & reg::rcc::cfgr_sw_mask) << 2);
  return value;
}

void RccModel::write(std::uint32_t offset, std::uint32_t value) { registers.write(offset, value); }

// --- TimerModel ---------------------------------------------------------------------------------

std::uint32_t TimerModel::read(std::uint32_t offset) {
  switch (offset) {
    case reg::tim::cr1: return cr1_;
    case reg::tim::cnt:
      if (running()) count_ += ticks_per_read_;
      return count_;
    case reg::tim::psc: return psc_;
    case reg::tim::arr: return arr_;
    default: return 0;
  }
}

void TimerModel::write(std::uint32_t offset, std::uint32_t value) {
  switch (offset) {
    case reg::tim::cr1: cr1_ = value; break;
    case reg::tim::cnt: count_ = value; break;
    case reg::tim::psc: psc_ = value & 0xFFFF; break;
    case reg::tim::arr: arr_ = value; break;
    case reg::tim::egr:
      if ((value & reg::tim::egr_ug) != 0) {
        prescaler_in_use_ = psc_;
        count_ = 0;
      }
      break;
    default: break;
  }
}

void TimerModel::advance(std::uint64_t ticks) {
  if (!running()) return;
  if (prescaler_in_use_ != 0 || arr_ != 0xFFFF'FFFFu) throw std::logic_error("TimerModel models the undivided 32-bit count only");
  count_ += static_cast<std::uint32_t>(ticks);
}

// --- ExtiModel ----------------------------------------------------------------------------------

std::uint32_t ExtiModel::Exti::read(std::uint32_t offset) {
  switch (offset) {
    case reg::exti::imr: return imr;
    case reg::exti::rtsr: return rtsr;
    case reg::exti::ftsr: return ftsr;
    case reg::exti::pr: return pr;
    default: return 0;
  }
}

void ExtiModel::Exti::write(std::uint32_t offset, std::uint32_t value) {
  switch (offset) {
    case reg::exti::imr: imr = value; break;
    case reg::exti::rtsr: rtsr = value; break;
    case reg::exti::ftsr: ftsr = value; break;
    case reg::exti::pr: pr &= ~value; break;  // rc_w1
    default: break;
  }
}

std::uint32_t ExtiModel::Nvic::read(std::uint32_t offset) {
  if (offset < 0x80) return enabled_[offset / 4];
  return enabled_[(offset - 0x80) / 4];
}

void ExtiModel::Nvic::write(std::uint32_t offset, std::uint32_t value) {
  if (offset < 0x80) enabled_[offset / 4] |= value;  // ISER: writing 1 enables
  else enabled_[(offset - 0x80) / 4] &= ~value;      // ICER: writing 1 disables
}

void ExtiModel::drive(int port, int pin, bool level) {
  const std::uint32_t bit = 1u << pin;
  const bool was = (levels_[port] & bit) != 0;
  levels_[port] = level ? levels_[port] | bit : levels_[port] & ~bit;
  gpio.write(reg::gpio::idr, levels_[port]);
  if (was == level) return;
  const std::uint32_t exticr = syscfg.at(reg::syscfg::exticr1 + 4u * static_cast<std::uint32_t>(pin / 4));
  const auto routed = static_cast<int>((exticr >> (4 * (pin % 4))) & 0xF);
  if (routed != port) return;
  const bool selected = level ? (exti.rtsr & bit) != 0 : (exti.ftsr & bit) != 0;
  // The pending bit is set on a selected edge even while masked (RM0090 §12.3.6); only the
  // interrupt request needs the mask.
  if (selected) exti.pr |= bit;
}

bool ExtiModel::interrupt_pending(int line, int irq) const {
  const std::uint32_t bit = 1u << line;
  return (exti.pr & exti.imr & bit) != 0 && nvic.enabled(irq);
}

// --- UsartDmaModel ------------------------------------------------------------------------------

std::uint32_t UsartDmaModel::Usart::read(std::uint32_t offset) {
  switch (offset) {
    case reg::usart::sr: return sr;
    case reg::usart::dr: ++dr_reads; return 0;
    case reg::usart::brr: return brr;
    case reg::usart::cr1: return cr1;
    case reg::usart::cr2: return cr2;
    case reg::usart::cr3: return cr3;
    default: return 0;
  }
}

void UsartDmaModel::Usart::write(std::uint32_t offset, std::uint32_t value) {
  switch (offset) {
    case reg::usart::brr: brr = value; break;
    case reg::usart::cr1: cr1 = value; break;
    case reg::usart::cr2: cr2 = value; break;
    case reg::usart::cr3: cr3 = value; break;
    default: break;
  }
}

std::uint32_t UsartDmaModel::Dma::read(std::uint32_t offset) {
  if (offset == reg::dma::lisr || offset == reg::dma::hisr) {
    const int first = offset == reg::dma::lisr ? 0 : 4;
    std::uint32_t value = 0;
    for (int s = first; s < first + 4; ++s) value |= flags[s] << reg::dma::flag_shift(s);
    return value;
  }
  if (offset < reg::dma::stream(0)) return 0;
  const int s = static_cast<int>((offset - reg::dma::stream(0)) / 0x18);
  const std::uint32_t field = (offset - reg::dma::stream(0)) % 0x18;
  const Stream& st = streams[s];
  switch (field) {
    case reg::dma::scr: return st.cr;
    case reg::dma::sndtr: return st.ndtr;
    case reg::dma::spar: return st.par;
    case reg::dma::sm0ar: return st.m0ar;
    case reg::dma::sfcr: return st.fcr;
    default: return 0;
  }
}

void UsartDmaModel::Dma::write(std::uint32_t offset, std::uint32_t value) {
  if (offset == reg::dma::lifcr || offset == reg::dma::hifcr) {
    const int first = offset == reg::dma::lifcr ? 0 : 4;
    for (int s = first; s < first + 4; ++s) flags[s] &= ~((value >> reg::dma::flag_shift(s)) & reg::dma::flags_all);
    return;
  }
  if (offset < reg::dma::stream(0)) return;
  const int s = static_cast<int>((offset - reg::dma::stream(0)) / 0x18);
  const std::uint32_t field = (offset - reg::dma::stream(0)) % 0x18;
  Stream& st = streams[s];
  const bool enabled = (st.cr & reg::dma::cr_en) != 0;
  // §10.5.5: while EN is 1 only EN itself (to stop the stream) may be written.
  if (enabled && !(field == reg::dma::scr && (value & ~reg::dma::cr_en) == (st.cr & ~reg::dma::cr_en))) {
    ++configured_while_enabled;
    return;
  }
  switch (field) {
    case reg::dma::scr:
      if (!enabled && (value & reg::dma::cr_en) != 0) {
        // Enabling with a flag of this stream still set is refused by the hardware (§10.3.17).
        if ((flags[s] & reg::dma::flags_all) != 0) {
          ++configured_while_enabled;
          return;
        }
        st.position = 0;
      }
      st.cr = value;
      break;
    case reg::dma::sndtr: st.ndtr = value & 0xFFFF; st.reload = st.ndtr; break;
    case reg::dma::spar: st.par = value; break;
    case reg::dma::sm0ar: st.m0ar = value; break;
    case reg::dma::sfcr: st.fcr = value; break;
    default: break;
  }
}

std::uint32_t UsartDmaModel::Dma::bus_address(const void* memory) {
  auto* bytes = static_cast<std::uint8_t*>(const_cast<void*>(memory));
  const auto address = 0x2000'0000u + static_cast<std::uint32_t>(regions_.size()) * 0x1'0000u;
  regions_.emplace_back(address, bytes);
  return address;
}

std::uint8_t* UsartDmaModel::Dma::memory_at(std::uint32_t address) {
  for (const auto& [base, memory] : regions_) {
    if (address >= base && address < base + 0x1'0000u) return memory + (address - base);
  }
  throw std::logic_error("DMA access to an address no buffer was handed out for");
}

void UsartDmaModel::step() {
  const bool transmitting = (usart.cr1 & reg::usart::cr1_ue) != 0 && (usart.cr1 & reg::usart::cr1_te) != 0 &&
                            (usart.cr3 & reg::usart::cr3_dmat) != 0;
  for (int s = 0; s < 8; ++s) {
    Dma::Stream& st = dma.streams[s];
    if ((st.cr & reg::dma::cr_en) == 0 || (st.cr & reg::dma::cr_dir_m2p) == 0 || !transmitting) continue;
    if (st.par != kDataRegisterAddress) throw std::logic_error("transmit stream not pointed at the USART's DR");
    if (st.ndtr == 0) continue;
    const std::uint32_t address = st.m0ar + ((st.cr & reg::dma::cr_minc) != 0 ? st.position : 0);
    sent_.push_back(*dma.memory_at(address));
    ++st.position;
    if (--st.ndtr == 0) {
      dma.flags[s] |= reg::dma::flag_tc;
      st.cr &= ~reg::dma::cr_en;  // normal mode: the stream stops
    } else if (st.ndtr == st.reload / 2) {
      dma.flags[s] |= reg::dma::flag_ht;
    }
  }
}

void UsartDmaModel::receive(std::uint8_t byte) {
  const bool receiving = (usart.cr1 & reg::usart::cr1_ue) != 0 && (usart.cr1 & reg::usart::cr1_re) != 0 &&
                         (usart.cr3 & reg::usart::cr3_dmar) != 0;
  if (!receiving) return;
  for (int s = 0; s < 8; ++s) {
    Dma::Stream& st = dma.streams[s];
    if ((st.cr & reg::dma::cr_en) == 0 || (st.cr & reg::dma::cr_dir_m2p) != 0) continue;
    if (st.par != kDataRegisterAddress) throw std::logic_error("receive stream not pointed at the USART's DR");
    *dma.memory_at(st.m0ar + st.position) = byte;
    ++st.position;
    if (--st.ndtr == st.reload / 2) dma.flags[s] |= reg::dma::flag_ht;
    if (st.ndtr == 0) {
      dma.flags[s] |= reg::dma::flag_tc;
      if ((st.cr & reg::dma::cr_circ) != 0) {
        st.ndtr = st.reload;
        st.position = 0;
      } else {
        st.cr &= ~reg::dma::cr_en;
      }
    }
    return;
  }
  usart.sr |= reg::usart::sr_ore;  // no stream took it: the next byte overran the data register
}

bool UsartDmaModel::interrupt_pending(int stream, int irq) const {
  const std::uint32_t cr = dma.streams[stream].cr;
  const bool tc = (dma.flags[stream] & reg::dma::flag_tc) != 0 && (cr & reg::dma::cr_tcie) != 0;
  return tc && nvic.enabled(irq);
}

// --- I2cModel -----------------------------------------------------------------------------------

std::uint32_t I2cModel::read(std::uint32_t offset) {
  switch (offset) {
    case reg::i2c::cr1: return cr1_;
    case reg::i2c::cr2: return cr2_;
    case reg::i2c::ccr: return ccr_;
    case reg::i2c::trise: return trise_;
    case reg::i2c::sr1: {
      std::uint32_t value = sr1_;
      if (phase_ == Phase::transmitting) value |= reg::i2c::sr1_txe | reg::i2c::sr1_btf;
      if (dr_full_) value |= reg::i2c::sr1_rxne;
      if (dr_full_ && shift_full_) value |= reg::i2c::sr1_btf;
      sr1_read_since_event_ = true;
      return value;
    }
    case reg::i2c::sr2: {
      const std::uint32_t value = (msl_ ? reg::i2c::sr2_msl : 0u) | (busy_ || hold_bus_busy ? reg::i2c::sr2_busy : 0u) |
                                  (tra_ ? reg::i2c::sr2_tra : 0u);
      if ((sr1_ & reg::i2c::sr1_addr) != 0 && sr1_read_since_event_) {
        sr1_ &= ~reg::i2c::sr1_addr;
        phase_ = reading_ ? Phase::receiving : Phase::transmitting;
        if (reading_) clock_byte_in();
      }
      return value;
    }
    case reg::i2c::dr: {
      const std::uint8_t value = dr_;
      on_dr_read();
      return value;
    }
    default: return 0;
  }
}

void I2cModel::write(std::uint32_t offset, std::uint32_t value) {
  switch (offset) {
    case reg::i2c::cr1: {
      if ((value & reg::i2c::cr1_swrst) != 0) {
        reset_peripheral();
        cr1_ = value;
        return;
      }
      cr1_ = value;
      if ((cr1_ & reg::i2c::cr1_pe) == 0) return;
      if ((cr1_ & reg::i2c::cr1_start) != 0) start();
      if ((cr1_ & reg::i2c::cr1_stop) != 0) stop();
      return;
    }
    case reg::i2c::cr2: cr2_ = value; return;
    case reg::i2c::ccr: ccr_ = value; return;
    case reg::i2c::trise: trise_ = value; return;
    case reg::i2c::sr1:
      sr1_ &= value | ~reg::i2c::sr1_errors;  // the error flags clear by writing 0
      return;
    case reg::i2c::dr: {
      const auto byte = static_cast<std::uint8_t>(value);
      if (phase_ == Phase::start_sent && (sr1_ & reg::i2c::sr1_sb) != 0 && sr1_read_since_event_) {
        sr1_ &= ~reg::i2c::sr1_sb;
        sr1_read_since_event_ = false;
        reading_ = (byte & 1u) != 0;
        if ((byte >> 1) != target_address) {
          sr1_ |= reg::i2c::sr1_af;
          phase_ = Phase::idle;
          return;
        }
        ack_latched_ = (cr1_ & reg::i2c::cr1_ack) != 0;
        tra_ = !reading_;
        sr1_ |= reg::i2c::sr1_addr;
        phase_ = Phase::address_sent;
        first_write_byte_ = true;
        last_acked_ = true;
        return;
      }
      if (phase_ == Phase::transmitting) {
        bytes_written_to_target.push_back(byte);
        if (first_write_byte_) {
          pointer_ = byte;
          first_write_byte_ = false;
          return;
        }
        if (nack_data_after_first) {
          sr1_ |= reg::i2c::sr1_af;
          phase_ = Phase::idle;
          return;
        }
        target_registers[pointer_++] = byte;
      }
      return;
    }
    default: return;
  }
}

void I2cModel::reset_peripheral() {
  // SWRST: every register and the protocol state back to reset; the bus and the target keep theirs.
  cr2_ = ccr_ = trise_ = sr1_ = 0;
  msl_ = busy_ = tra_ = sr1_read_since_event_ = false;
  phase_ = Phase::idle;
  reading_ = false;
  first_write_byte_ = true;
  dr_full_ = shift_full_ = false;
  last_acked_ = ack_latched_ = true;
  ++resets_;
}

void I2cModel::start() {
  if (hold_bus_busy) return;  // SDA held low: the START cannot go out, SB never comes
  cr1_ &= ~reg::i2c::cr1_start;
  if (lose_arbitration) {
    lose_arbitration = false;
    sr1_ |= reg::i2c::sr1_arlo;
    msl_ = false;
    phase_ = Phase::idle;
    return;
  }
  msl_ = true;
  busy_ = true;
  sr1_ |= reg::i2c::sr1_sb;
  sr1_read_since_event_ = false;
  phase_ = Phase::start_sent;
}

void I2cModel::stop() {
  cr1_ &= ~reg::i2c::cr1_stop;
  if (!msl_) return;
  ++stops;
  msl_ = false;
  busy_ = false;
  tra_ = false;
  phase_ = Phase::idle;
}

void I2cModel::clock_byte_in() {
  // Bytes keep coming while a register is free to take them and the last one was ACKed.
  while (phase_ == Phase::receiving && !shift_full_ && last_acked_) {
    const std::uint8_t byte = target_registers[pointer_++];
    ++bytes_clocked_from_target;
    const bool ack_now = (cr1_ & reg::i2c::cr1_ack) != 0;
    bool ack = ack_now;
    if ((cr1_ & reg::i2c::cr1_pos) != 0) {
      ack = ack_latched_;
      ack_latched_ = ack_now;
    }
    last_acked_ = ack;
    if (!dr_full_) {
      dr_ = byte;
      dr_full_ = true;
    } else {
      shift_ = byte;
      shift_full_ = true;
    }
  }
}

void I2cModel::on_dr_read() {
  if (!dr_full_) return;
  dr_full_ = false;
  if (shift_full_) {
    dr_ = shift_;
    dr_full_ = true;
    shift_full_ = false;
  }
  clock_byte_in();
}

}  // namespace driftless::test
