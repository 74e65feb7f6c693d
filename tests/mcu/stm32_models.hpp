#pragma once
// Register-level models of the STM32F4 peripherals the board image drives (RM0090), each behind
// hal::mcu::Registers as the chip's registers are, so that the backends are tested as they run:
//   TimerModel        TIM2: a 32-bit counter that moves on by a fixed number of ticks per read;
//                     the prescaler and the counter load only through an update event (EGR.UG).
//   RegisterFile      plain registers (GPIO mode and pull, SYSCFG) that keep what is written.
//   ExtiModel         EXTI with its GPIO input and NVIC: a pin edge of the selected kind on a line
//                     routed to that port and unmasked sets the pending bit; PR clears by writing 1.
//   UsartDmaModel     USART1 and DMA2: BRR, the DMA streams' enable, counts, flags (cleared
//                     through LIFCR/HIFCR), a memory-to-peripheral stream that sends one byte per
//                     step while the USART transmits by DMA, a circular peripheral-to-memory stream.
//   I2cModel          the I2C master with one target device on the bus; see its own comment.
#include <cstdint>
#include <map>
#include <vector>

#include "driftless/hal/mcu/registers.hpp"
#include "driftless/hal/mcu/stm32f4_registers.hpp"

namespace driftless::test {

class RegisterFile : public hal::mcu::Registers {
 public:
  std::uint32_t read(std::uint32_t offset) override { return registers_[offset]; }
  void write(std::uint32_t offset, std::uint32_t value) override { registers_[offset] = value; }
  std::uint32_t at(std::uint32_t offset) { return registers_[offset]; }

 private:
  std::map<std::uint32_t, std::uint32_t> registers_;
};

// RCC: the oscillator and PLL ready bits follow their enables (at once, or never for a board
// without a crystal), SWS follows SW; the other registers keep what is written.
class RccModel final : public hal::mcu::Registers {
 public:
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;
  bool crystal_present = true;
  RegisterFile registers;
};

class TimerModel final : public hal::mcu::Registers {
 public:
  explicit TimerModel(std::uint32_t ticks_per_read) : ticks_per_read_(ticks_per_read) {}
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;

  // Time passing without anyone reading the counter.
  void advance(std::uint64_t ticks);
  void set_count(std::uint32_t count) { count_ = count; }
  std::uint32_t count() const { return count_; }
  bool running() const { return (cr1_ & hal::mcu::stm32f4::tim::cr1_cen) != 0; }
  std::uint32_t prescaler_in_use() const { return prescaler_in_use_; }
  std::uint32_t auto_reload() const { return arr_; }

 private:
  std::uint32_t ticks_per_read_;
  std::uint32_t cr1_ = 0;
  std::uint32_t psc_ = 0;
  std::uint32_t prescaler_in_use_ = 0xFFFF;  // whatever it was before: only an update loads psc_
  std::uint32_t arr_ = 0;
  std::uint32_t count_ = 0x1234'5678;  // not 0 at reset of the model: the backend must clear it
};

class ExtiModel {
 public:
  RegisterFile gpio;
  RegisterFile syscfg;
  class Exti final : public hal::mcu::Registers {
   public:
    std::uint32_t read(std::uint32_t offset) override;
    void write(std::uint32_t offset, std::uint32_t value) override;
    std::uint32_t imr = 0, rtsr = 0, ftsr = 0, pr = 0;
  } exti;
  class Nvic final : public hal::mcu::Registers {
   public:
    std::uint32_t read(std::uint32_t offset) override;
    void write(std::uint32_t offset, std::uint32_t value) override;
    bool enabled(int irq) const { return (enabled_[irq / 32] >> (irq % 32)) & 1u; }

   private:
    std::uint32_t enabled_[4] = {};
  } nvic;

  // The pin `pin` of port `port` goes to `level` (GPIO IDR follows; an edge may set PR).
  void drive(int port, int pin, bool level);
  // Whether the line's interrupt would be taken now (pending and enabled in EXTI and NVIC).
  bool interrupt_pending(int line, int irq) const;

 private:
  std::uint32_t levels_[8] = {};
};

class UsartDmaModel {
 public:
  class Usart final : public hal::mcu::Registers {
   public:
    std::uint32_t read(std::uint32_t offset) override;
    void write(std::uint32_t offset, std::uint32_t value) override;
    std::uint32_t sr = hal::mcu::stm32f4::usart::sr_txe | hal::mcu::stm32f4::usart::sr_tc;
    std::uint32_t brr = 0, cr1 = 0, cr2 = 0, cr3 = 0;
    std::uint32_t dr_reads = 0;
  } usart;
  class Dma final : public hal::mcu::BusMasterRegisters {
   public:
    std::uint32_t read(std::uint32_t offset) override;
    void write(std::uint32_t offset, std::uint32_t value) override;
    std::uint32_t bus_address(const void* memory) override;
    std::uint8_t* memory_at(std::uint32_t address);

    struct Stream {
      std::uint32_t cr = 0, ndtr = 0, par = 0, m0ar = 0, fcr = 0;
      std::uint32_t reload = 0;  // NDTR as last written, for circular mode
      std::uint32_t position = 0;
    };
    Stream streams[8];
    std::uint32_t flags[8] = {};  // per stream, in the low six bits' layout
    std::uint32_t configured_while_enabled = 0;

   private:
    std::vector<std::pair<std::uint32_t, std::uint8_t*>> regions_;
  } dma;
  ExtiModel::Nvic nvic;

  static constexpr std::uint32_t kDataRegisterAddress = 0x4001'1004u;
  // The line moves on by one byte time: the transmit stream hands the USART one byte (if any).
  void step();
  // A byte from the far end: the receive stream writes it into its ring.
  void receive(std::uint8_t byte);
  bool interrupt_pending(int stream, int irq) const;
  const std::vector<std::uint8_t>& sent() const { return sent_; }

 private:
  std::vector<std::uint8_t> sent_;
};

// The I2C master in the instant-bus approximation: every bus event completes the moment the
// software allows it, so software is always "too slow", the worst case for the reception
// sequences. A byte is clocked from the target as soon as the shift register is free and the
// previous byte was ACKed; its ACK is the ACK bit at that moment, or with POS the ACK bit as it
// was when the previous byte (or the address) completed. BTF is set while DR and the shift
// register are both full. The target is a register file with an auto-incrementing pointer that
// records every byte it is clocked for.
class I2cModel final : public hal::mcu::Registers {
 public:
  std::uint32_t read(std::uint32_t offset) override;
  void write(std::uint32_t offset, std::uint32_t value) override;

  std::uint8_t target_address = 0x68;
  std::uint8_t target_registers[256] = {};
  std::uint32_t bytes_clocked_from_target = 0;
  std::vector<std::uint8_t> bytes_written_to_target;
  std::uint32_t stops = 0;
  bool hold_bus_busy = false;          // a device holds SDA low: BUSY stays set, no START goes out
  bool nack_data_after_first = false;  // the target refuses every data byte after the register address
  bool lose_arbitration = false;       // another master wins the next START
  std::uint32_t cr1() const { return cr1_; }
  std::uint32_t cr2() const { return cr2_; }
  std::uint32_t ccr() const { return ccr_; }
  std::uint32_t trise() const { return trise_; }
  std::uint32_t resets() const { return resets_; }

 private:
  enum class Phase : std::uint8_t { idle, start_sent, address_sent, transmitting, receiving };
  void reset_peripheral();
  void start();
  void stop();
  void clock_byte_in();
  void on_dr_read();

  std::uint32_t cr1_ = 0, cr2_ = 0, ccr_ = 0, trise_ = 0;
  std::uint32_t sr1_ = 0;
  bool msl_ = false, busy_ = false, tra_ = false;
  bool sr1_read_since_event_ = false;
  Phase phase_ = Phase::idle;
  bool reading_ = false;
  bool first_write_byte_ = true;
  std::uint8_t pointer_ = 0;
  bool dr_full_ = false, shift_full_ = false;
  std::uint8_t dr_ = 0, shift_ = 0;
  bool last_acked_ = true;
  bool ack_latched_ = true;
  std::uint32_t resets_ = 0;
};

}  // namespace driftless::test
