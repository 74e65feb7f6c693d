#pragma once
// An STM32F4 I2C peripheral as the bus master (RM0090 §27), polled. Reads follow the manual's
// sequences that never depend on how fast the software is (§27.3.3, "method 2"): one byte with ACK
// cleared before ADDR is, two with POS, more by holding the last three on BTF, so the device is
// never clocked for a byte beyond those asked for (a FIFO would lose it). Each transfer has a
// deadline on the clock; a bus that does not come free, a start that is not sent or a byte that
// does not move in time is a timeout, after which the peripheral is reset and set up again.
#include <cstdint>

#include "driftless/hal/clock.hpp"
#include "driftless/hal/i2c_bus.hpp"
#include "driftless/hal/mcu/registers.hpp"

namespace driftless::hal::mcu {

class Stm32I2c final : public I2cBus {
 public:
  // `pclk1_hz`: the APB1 clock (2…42 MHz on an STM32F405); `bus_hz` up to 400 kHz.
  Stm32I2c(Registers& i2c, MonotonicClock& clock, std::uint32_t pclk1_hz, std::uint32_t bus_hz = 400'000);

  I2cStatus transfer(std::uint8_t address, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  I2cCapabilities capabilities() const override { return {0xFFFF, 0xFFFF, true}; }

  // Times the peripheral was reset after a timeout or a bus error.
  std::uint32_t resets() const { return resets_; }

 private:
  enum class Wait : std::uint8_t { done, nack, bus_error, timeout };

  void configure();
  Wait wait_sr1(std::uint32_t bits, TimeNs deadline);
  Wait send_address(std::uint8_t address, bool read, TimeNs deadline);
  void clear_addr();
  I2cStatus fail(Wait why, bool address_phase);
  I2cStatus receive(std::span<std::uint8_t> rx, TimeNs deadline);

  Registers& i2c_;
  MonotonicClock& clock_;
  std::uint32_t pclk1_hz_;
  std::uint32_t bus_hz_;
  std::uint32_t resets_ = 0;
};

}  // namespace driftless::hal::mcu
