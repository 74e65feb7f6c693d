#include "driftless/drivers/pca9685.hpp"

#include <array>
#include <cmath>

namespace driftless::drv {

using namespace pca9685;

std::string_view to_string(Pca9685Status status) {
  switch (status) {
    case Pca9685Status::ok: return "ok";
    case Pca9685Status::bus_nack: return "I2C not acknowledged";
    case Pca9685Status::bus_error: return "I2C bus error";
    case Pca9685Status::frequency_out_of_range: return "PWM frequency needs a prescale outside 3..255";
    case Pca9685Status::readback_mismatch: return "PRE_SCALE or MODE1 read back wrong";
    case Pca9685Status::not_initialized: return "PCA9685 not initialised";
    case Pca9685Status::bad_channel: return "PCA9685 channel above 15";
    case Pca9685Status::pulse_out_of_range: return "pulse or period does not fit the PCA9685 period";
    case Pca9685Status::bad_config: return "invalid PCA9685 address";
  }
  return "unknown PCA9685 status";
}

std::uint8_t pca9685_prescale_for(double frequency_hz, double oscillator_hz) {
  if (!(frequency_hz > 0.0) || !(oscillator_hz > 0.0)) return 0;
  const double p = std::round(oscillator_hz / (kCounterSteps * frequency_hz)) - 1.0;
  if (!(p >= kPrescaleMin && p <= kPrescaleMax)) return 0;
  return static_cast<std::uint8_t>(p);
}

double pca9685_frequency_for(std::uint8_t prescale, double oscillator_hz) {
  return oscillator_hz / (kCounterSteps * (static_cast<double>(prescale) + 1.0));
}

Pca9685::Pca9685(hal::I2cBus& bus, hal::MonotonicClock& clock, const Pca9685Config& config)
    : bus_(bus), clock_(clock), config_(config) {}

double Pca9685::period_ns() const { return frequency_hz_ > 0.0 ? 1e9 / frequency_hz_ : 0.0; }
double Pca9685::tick_ns() const { return period_ns() / kCounterSteps; }

Pca9685Status Pca9685::account(hal::I2cStatus status) {
  ++counters_.bus_transactions;
  switch (status) {
    case hal::I2cStatus::ok: return Pca9685Status::ok;
    case hal::I2cStatus::nack_address:
    case hal::I2cStatus::nack_data: ++counters_.bus_nacks; return Pca9685Status::bus_nack;
    case hal::I2cStatus::timeout:
    case hal::I2cStatus::bus_error:
    case hal::I2cStatus::unsupported: break;
  }
  ++counters_.bus_errors;
  return Pca9685Status::bus_error;
}

Pca9685Status Pca9685::write(Register r, std::uint8_t value) {
  return account(hal::write_register(bus_, config_.address, reg(r), value));
}

Pca9685Status Pca9685::read(Register r, std::uint8_t& value) {
  return account(hal::read_register(bus_, config_.address, reg(r), value));
}

// With MODE1.AI set the chip steps through ON_L, ON_H, OFF_L, OFF_H, so one transfer updates a
// channel atomically (outputs change at the STOP, MODE2.OCH = 0).
Pca9685Status Pca9685::write_led_block(std::uint8_t first_reg, std::uint16_t on_word, std::uint16_t off_word) {
  const std::array<std::uint8_t, 5> tx{first_reg, static_cast<std::uint8_t>(on_word & 0xFF),
                                       static_cast<std::uint8_t>(on_word >> 8),
                                       static_cast<std::uint8_t>(off_word & 0xFF),
                                       static_cast<std::uint8_t>(off_word >> 8)};
  return account(bus_.write(config_.address, tx));
}

Pca9685Status Pca9685::init() {
  initialized_ = false;
  if (config_.address < 0x40 || config_.address > 0x7F || config_.address == kAllCallAddress) {
    return Pca9685Status::bad_config;
  }
  const std::uint8_t prescale = pca9685_prescale_for(config_.frequency_hz, config_.oscillator_hz);
  if (prescale == 0) return Pca9685Status::frequency_out_of_range;

  std::uint8_t mode1 = 0;
  Pca9685Status s = read(Register::MODE1, mode1);
  // PRE_SCALE only takes writes while asleep. ALLCALL off: 0x70 is also a common I2C-mux address.
  if (s == Pca9685Status::ok) s = write(Register::MODE1, MODE1_BIT::AI | MODE1_BIT::SLEEP);
  // Reset-safe: whatever a previous run left on the outputs, every channel is low from here on.
  if (s == Pca9685Status::ok) s = write_led_block(reg(Register::ALL_LED_ON_L), 0, kFullBit << 8);
  if (s == Pca9685Status::ok) s = write(Register::PRE_SCALE, prescale);
  if (s == Pca9685Status::ok) s = write(Register::MODE2, config_.totem_pole ? MODE2_BIT::OUTDRV : 0);
  if (s == Pca9685Status::ok) s = write(Register::MODE1, MODE1_BIT::AI);
  if (s != Pca9685Status::ok) return s;
  clock_.sleep_until(clock_.now() + kOscillatorStartupNs);

  // RESTART reads 1 when PWM was running before SLEEP; writing 1 clears it and resumes the channels.
  if (s = read(Register::MODE1, mode1); s != Pca9685Status::ok) return s;
  if ((mode1 & MODE1_BIT::RESTART) != 0) {
    if (s = write(Register::MODE1, MODE1_BIT::RESTART | MODE1_BIT::AI); s != Pca9685Status::ok) return s;
    if (s = read(Register::MODE1, mode1); s != Pca9685Status::ok) return s;
  }
  std::uint8_t prescale_back = 0;
  if (s = read(Register::PRE_SCALE, prescale_back); s != Pca9685Status::ok) return s;
  const bool mode_ok = (mode1 & (MODE1_BIT::SLEEP | MODE1_BIT::AI)) == MODE1_BIT::AI;
  if (prescale_back != prescale || !mode_ok) {
    ++counters_.readback_mismatches;
    return Pca9685Status::readback_mismatch;
  }
  prescale_ = prescale_back;
  frequency_hz_ = pca9685_frequency_for(prescale_back, config_.oscillator_hz);
  initialized_ = true;
  return Pca9685Status::ok;
}

Pca9685Status Pca9685::check() {
  if (!initialized_) return Pca9685Status::not_initialized;
  std::uint8_t mode1 = 0;
  std::uint8_t prescale = 0;
  Pca9685Status s = read(Register::MODE1, mode1);
  if (s == Pca9685Status::ok) s = read(Register::PRE_SCALE, prescale);
  if (s != Pca9685Status::ok) return s;
  if ((mode1 & (MODE1_BIT::SLEEP | MODE1_BIT::AI)) != MODE1_BIT::AI || prescale != prescale_) {
    ++counters_.readback_mismatches;
    return Pca9685Status::readback_mismatch;
  }
  return Pca9685Status::ok;
}

Pca9685Status Pca9685::set_channel_ticks(std::uint8_t channel, std::uint16_t on, std::uint16_t off) {
  if (!initialized_) return Pca9685Status::not_initialized;
  if (channel >= kChannelCount) return Pca9685Status::bad_channel;
  return write_led_block(channel_register(channel), on & 0x0FFF, off & 0x0FFF);
}

Pca9685Status Pca9685::set_channel_full_off(std::uint8_t channel) {
  if (!initialized_) return Pca9685Status::not_initialized;
  if (channel >= kChannelCount) return Pca9685Status::bad_channel;
  return write_led_block(channel_register(channel), 0, kFullBit << 8);
}

std::uint16_t Pca9685::ticks_for_pulse_ns(std::uint32_t pulse_ns) const {
  const double tick = tick_ns();
  if (!(tick > 0.0)) return 0;
  const double ticks = std::round(static_cast<double>(pulse_ns) / tick);
  return ticks >= kCounterSteps ? kCounterSteps : static_cast<std::uint16_t>(ticks);
}

Pca9685Status Pca9685::set_channel_pulse_ns(std::uint8_t channel, std::uint32_t pulse_ns) {
  if (!initialized_) return Pca9685Status::not_initialized;
  if (channel >= kChannelCount) return Pca9685Status::bad_channel;
  const std::uint16_t ticks = ticks_for_pulse_ns(pulse_ns);
  if (ticks == 0) return set_channel_full_off(channel);
  if (ticks >= kCounterSteps) return write_led_block(channel_register(channel), kFullBit << 8, 0);
  return write_led_block(channel_register(channel), 0, ticks);
}

hal::PwmStatus Pca9685PwmOutput::map(Pca9685Status status) {
  last_status_ = status;
  switch (status) {
    case Pca9685Status::ok: return hal::PwmStatus::ok;
    case Pca9685Status::bad_channel:
    case Pca9685Status::pulse_out_of_range:
    case Pca9685Status::frequency_out_of_range: return hal::PwmStatus::out_of_range;
    case Pca9685Status::bus_nack:
    case Pca9685Status::bus_error:
    case Pca9685Status::readback_mismatch:
    case Pca9685Status::not_initialized:
    case Pca9685Status::bad_config: break;
  }
  return hal::PwmStatus::io_error;
}

hal::PwmStatus Pca9685PwmOutput::set_period_ns(std::uint32_t period_ns) {
  if (!chip_.initialized()) return map(Pca9685Status::not_initialized);
  if (channel_ >= pca9685::kChannelCount) return map(Pca9685Status::bad_channel);
  const double chip_period = chip_.period_ns();
  if (std::abs(static_cast<double>(period_ns) - chip_period) > 0.02 * chip_period) {
    return map(Pca9685Status::pulse_out_of_range);
  }
  return map(Pca9685Status::ok);
}

hal::PwmStatus Pca9685PwmOutput::set_pulse_ns(std::uint32_t pulse_ns) {
  if (!chip_.initialized()) return map(Pca9685Status::not_initialized);
  if (channel_ >= pca9685::kChannelCount) return map(Pca9685Status::bad_channel);
  if (static_cast<double>(pulse_ns) > chip_.period_ns()) return map(Pca9685Status::pulse_out_of_range);
  pulse_ns_ = pulse_ns;
  return enabled_ ? apply() : map(Pca9685Status::ok);
}

hal::PwmStatus Pca9685PwmOutput::set_enabled(bool enabled) {
  enabled_ = enabled;
  return apply();
}

hal::PwmStatus Pca9685PwmOutput::apply() {
  if (!enabled_) return map(chip_.set_channel_full_off(channel_));
  return map(chip_.set_channel_pulse_ns(channel_, pulse_ns_));
}

std::uint32_t Pca9685PwmOutput::applied_pulse_ns() const {
  const std::uint16_t ticks = chip_.ticks_for_pulse_ns(pulse_ns_);
  return static_cast<std::uint32_t>(std::lround(ticks * chip_.tick_ns()));
}

}  // namespace driftless::drv
