#pragma once
// PCA9685 PWM controller: one chip-wide frequency, sixteen channels. Pca9685PwmOutput exposes one
// channel as a hal::PwmOutput, so a Servo drives it the same way it drives a sysfs PWM line.
#include <cstdint>
#include <string_view>

#include "driftless/drivers/pca9685_registers.hpp"
#include "driftless/hal/clock.hpp"
#include "driftless/hal/i2c_bus.hpp"
#include "driftless/hal/pwm.hpp"

namespace driftless::drv {

struct Pca9685Config {
  std::uint8_t address = pca9685::kDefaultAddress;
  double frequency_hz = 50.0;  // hobby servos
  // The internal RC oscillator is nominally 25 MHz; boards measured against a scope may set
  // their own figure so pulse widths come out right.
  double oscillator_hz = pca9685::kInternalOscillatorHz;
  bool totem_pole = true;  // MODE2.OUTDRV: servos want a driven output, not open drain
};

enum class Pca9685Status : std::uint8_t {
  ok,
  bus_nack,
  bus_error,
  frequency_out_of_range,  // needs a prescale outside 3..255
  readback_mismatch,       // PRE_SCALE or MODE1 did not read back as written
  not_initialized,
  bad_channel,  // channel index above 15
  pulse_out_of_range,  // pulse longer than the period, or a period the chip is not running at
  bad_config,   // address outside 0x40..0x7F, or the all-call address 0x70
};

std::string_view to_string(Pca9685Status status);

struct Pca9685Counters {
  std::uint32_t bus_nacks = 0;
  std::uint32_t bus_errors = 0;
  std::uint32_t readback_mismatches = 0;
  std::uint64_t bus_transactions = 0;
};

// prescale = round(f_osc / (4096 f)) - 1, the data sheet's formula; 0 when out of range.
std::uint8_t pca9685_prescale_for(double frequency_hz, double oscillator_hz);
double pca9685_frequency_for(std::uint8_t prescale, double oscillator_hz);

class Pca9685 {
 public:
  Pca9685(hal::I2cBus& bus, hal::MonotonicClock& clock, const Pca9685Config& config);

  // Start-up: sleep, every output full off, PRE_SCALE, MODE2, wake, wait for the oscillator,
  // RESTART if the chip asks for it, then read back. Blocks for about 0.5 ms on the clock.
  Pca9685Status init();

  // Whether the chip still runs as init() left it: MODE1 awake with auto-increment, PRE_SCALE
  // unchanged. readback_mismatch means it lost its configuration (a brown-out wakes it asleep
  // with every output off) and needs init() again; bus_nack that it does not answer now.
  Pca9685Status check();

  bool initialized() const { return initialized_; }
  std::uint8_t prescale() const { return prescale_; }
  double frequency_hz() const { return frequency_hz_; }  // from the read-back prescale
  double period_ns() const;
  double tick_ns() const;  // one of the 4096 counter steps

  // One 5-byte transfer: LEDn_ON_L, ON_H, OFF_L, OFF_H after the register address.
  Pca9685Status set_channel_ticks(std::uint8_t channel, std::uint16_t on, std::uint16_t off);
  Pca9685Status set_channel_full_off(std::uint8_t channel);
  // High from counter 0 for the nearest whole number of ticks; 0 ns is full off.
  Pca9685Status set_channel_pulse_ns(std::uint8_t channel, std::uint32_t pulse_ns);
  std::uint16_t ticks_for_pulse_ns(std::uint32_t pulse_ns) const;

  const Pca9685Counters& counters() const { return counters_; }
  const Pca9685Config& config() const { return config_; }

 private:
  Pca9685Status write(pca9685::Register r, std::uint8_t value);
  Pca9685Status read(pca9685::Register r, std::uint8_t& value);
  Pca9685Status write_led_block(std::uint8_t first_reg, std::uint16_t on_word, std::uint16_t off_word);
  Pca9685Status account(hal::I2cStatus status);

  hal::I2cBus& bus_;
  hal::MonotonicClock& clock_;
  Pca9685Config config_;
  Pca9685Counters counters_;
  bool initialized_ = false;
  std::uint8_t prescale_ = 0;
  double frequency_hz_ = 0.0;
};

// One PCA9685 channel as a hal::PwmOutput. The period is the chip's: set_period_ns accepts a
// request within 2 % of it (50 Hz servos on a 50.03 Hz chip) and refuses others.
class Pca9685PwmOutput final : public hal::PwmOutput {
 public:
  Pca9685PwmOutput(Pca9685& chip, std::uint8_t channel) : chip_(chip), channel_(channel) {}

  hal::PwmStatus set_period_ns(std::uint32_t period_ns) override;
  hal::PwmStatus set_pulse_ns(std::uint32_t pulse_ns) override;
  hal::PwmStatus set_enabled(bool enabled) override;
  std::uint32_t applied_pulse_ns() const override;

  std::uint8_t channel() const { return channel_; }
  bool enabled() const { return enabled_; }
  std::uint32_t pulse_ns() const { return pulse_ns_; }
  Pca9685Status last_status() const { return last_status_; }

 private:
  hal::PwmStatus apply();
  hal::PwmStatus map(Pca9685Status status);

  Pca9685& chip_;
  std::uint8_t channel_;
  std::uint32_t pulse_ns_ = 0;
  bool enabled_ = false;
  Pca9685Status last_status_ = Pca9685Status::ok;
};

}  // namespace driftless::drv
