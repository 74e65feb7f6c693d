#include "driftless/sim_hal/mpu6050_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace driftless::sim {
namespace {

using namespace mpu6050;
using RA = RegisterAccess;

// {address, name, access, reset value, writable bits, simulated bits}; RM-MPU-6000A rev 4.2.
std::vector<RegisterSpec> register_map() {
  std::vector<RegisterSpec> map = {
      {reg::SMPLRT_DIV, "SMPLRT_DIV", RA::read_write, 0x00, 0xFF, 0xFF},
      {reg::CONFIG, "CONFIG", RA::read_write, 0x00, 0x3F, bit::DLPF_CFG_MASK},
      {reg::GYRO_CONFIG, "GYRO_CONFIG", RA::read_write, 0x00, 0xF8, bit::FS_SEL_MASK},
      {reg::ACCEL_CONFIG, "ACCEL_CONFIG", RA::read_write, 0x00, 0xF8, bit::FS_SEL_MASK},
      {reg::FIFO_EN, "FIFO_EN", RA::read_write, 0x00, 0xFF, 0xF8},
      {reg::I2C_MST_CTRL, "I2C_MST_CTRL", RA::read_write, 0x00, 0xFF, 0x00},
      {reg::I2C_MST_STATUS, "I2C_MST_STATUS", RA::read_only, 0x00, 0x00, 0x00},
      {reg::INT_PIN_CFG, "INT_PIN_CFG", RA::read_write, 0x00, 0xFE,
       static_cast<std::uint8_t>(0xFE & ~bit::FSYNC_INT_EN)},
      {reg::INT_ENABLE, "INT_ENABLE", RA::read_write, 0x00, 0x19, bit::FIFO_OFLOW | bit::DATA_RDY},
      {reg::INT_STATUS, "INT_STATUS", RA::read_only, 0x00, 0x00, 0x00},
      {reg::TEMP_OUT_H, "TEMP_OUT_H", RA::read_only, 0x00, 0x00, 0x00},
      {reg::TEMP_OUT_L, "TEMP_OUT_L", RA::read_only, 0x00, 0x00, 0x00},
      {reg::I2C_MST_DELAY_CTRL, "I2C_MST_DELAY_CTRL", RA::read_write, 0x00, 0x9F, 0x00},
      {reg::SIGNAL_PATH_RESET, "SIGNAL_PATH_RESET", RA::read_write, 0x00, 0x07, 0x07},
      {reg::USER_CTRL, "USER_CTRL", RA::read_write, 0x00, 0x67, 0x47},
      {reg::PWR_MGMT_1, "PWR_MGMT_1", RA::read_write, kPwrMgmt1Reset, 0xEF,
       bit::DEVICE_RESET | bit::SLEEP | bit::TEMP_DIS | bit::CLKSEL_MASK},
      {reg::PWR_MGMT_2, "PWR_MGMT_2", RA::read_write, 0x00, 0xFF, 0xC0},
      {reg::FIFO_COUNTH, "FIFO_COUNTH", RA::read_only, 0x00, 0x00, 0x00},
      {reg::FIFO_COUNTL, "FIFO_COUNTL", RA::read_only, 0x00, 0x00, 0x00},
      {reg::FIFO_R_W, "FIFO_R_W", RA::read_write, 0x00, 0xFF, 0xFF},
      {reg::WHO_AM_I, "WHO_AM_I", RA::read_only, kWhoAmI, 0x00, 0x00},
  };
  static constexpr std::string_view kOutNames[] = {"ACCEL_XOUT_H", "ACCEL_XOUT_L", "ACCEL_YOUT_H", "ACCEL_YOUT_L",
                                                   "ACCEL_ZOUT_H", "ACCEL_ZOUT_L"};
  static constexpr std::string_view kGyroNames[] = {"GYRO_XOUT_H", "GYRO_XOUT_L", "GYRO_YOUT_H", "GYRO_YOUT_L",
                                                    "GYRO_ZOUT_H", "GYRO_ZOUT_L"};
  for (std::uint8_t i = 0; i < 6; ++i) {
    map.push_back({static_cast<std::uint8_t>(reg::ACCEL_XOUT_H + i), kOutNames[i], RA::read_only, 0, 0, 0});
    map.push_back({static_cast<std::uint8_t>(reg::GYRO_XOUT_H + i), kGyroNames[i], RA::read_only, 0, 0, 0});
  }
  // Auxiliary I2C master: declared so a driver touching it is told it is not simulated.
  for (std::uint8_t r = reg::I2C_SLV0_ADDR; r <= reg::I2C_SLV4_DI; ++r) {
    map.push_back({r, "I2C_SLVx", r == reg::I2C_SLV4_DI ? RA::read_only : RA::read_write, 0, 0xFF, 0x00});
  }
  for (std::uint8_t r = reg::EXT_SENS_DATA_00; r <= reg::EXT_SENS_DATA_23; ++r) {
    map.push_back({r, "EXT_SENS_DATA", RA::read_only, 0, 0, 0});
  }
  for (std::uint8_t r = reg::I2C_SLV0_DO; r <= reg::I2C_SLV3_DO; ++r) {
    map.push_back({r, "I2C_SLVx_DO", RA::read_write, 0, 0xFF, 0x00});
  }
  return map;
}

std::int16_t quantize(double value_lsb) {
  const double clamped = std::clamp(std::nearbyint(value_lsb), -32768.0, 32767.0);
  return static_cast<std::int16_t>(clamped);
}

void put_be16(std::uint8_t* out, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  out[0] = static_cast<std::uint8_t>(u >> 8);
  out[1] = static_cast<std::uint8_t>(u & 0xFF);
}

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

Mpu6050Model::Mpu6050Model(ImuSignalSource& source, Mpu6050Config config)
    : source_(source), config_(config), bank_("MPU6050", register_map()) {
  if (!(std::abs(config_.clock_frequency_error) < 0.1)) {
    throw std::invalid_argument("Mpu6050Model: clock frequency error must be well below 10 %");
  }
  configure_filters();
}

void Mpu6050Model::connect_interrupt(SimGpioLine* line) {
  int_line_ = line;
  drive_pin(0);
}

std::string Mpu6050Model::describe_errors() const {
  std::string text;
  for (const RegisterError& e : bank_.errors()) text += bank_.describe(e) + "\n";
  return text;
}

// ---- bus side -------------------------------------------------------------------------------

hal::I2cStatus Mpu6050Model::on_transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx,
                                         hal::TimeNs t) {
  if (!tx.empty()) {
    pointer_ = tx[0];
    for (std::size_t i = 1; i < tx.size(); ++i) {
      write_register(pointer_, tx[i], t);
      if (pointer_ != reg::FIFO_R_W) ++pointer_;  // FIFO_R_W bursts stay on the FIFO port
    }
  }
  for (std::uint8_t& byte : rx) {
    byte = read_register(pointer_, t);
    if (pointer_ != reg::FIFO_R_W) ++pointer_;
  }
  if (!rx.empty() && (bank_.get(reg::INT_PIN_CFG) & bit::INT_RD_CLEAR) != 0) clear_interrupt_status(t);
  return hal::I2cStatus::ok;
}

std::uint8_t Mpu6050Model::read_register(std::uint8_t reg, hal::TimeNs t) {
  if (!bank_.check_read(reg, t)) return 0;
  switch (reg) {
    case reg::FIFO_R_W: return fifo_pop();
    case reg::FIFO_COUNTH:
      fifo_count_latched_ = static_cast<std::uint16_t>(fifo_count_);
      return static_cast<std::uint8_t>(fifo_count_latched_ >> 8);
    case reg::FIFO_COUNTL: return static_cast<std::uint8_t>(fifo_count_latched_ & 0xFF);
    case reg::WHO_AM_I: return t < foreign_until_ ? foreign_who_am_i_ : bank_.get(reg);
    case reg::INT_STATUS: {
      const std::uint8_t status = bank_.get(reg::INT_STATUS);
      clear_interrupt_status(t);
      return status;
    }
    default: return bank_.get(reg);
  }
}

void Mpu6050Model::write_register(std::uint8_t reg, std::uint8_t value, hal::TimeNs t) {
  if (!bank_.check_write(reg, value, t)) return;
  switch (reg) {
    case reg::PWR_MGMT_1: write_pwr_mgmt_1(value, t); return;
    case reg::USER_CTRL: write_user_ctrl(t, value); return;
    case reg::SIGNAL_PATH_RESET: signal_path_reset(value); return;  // self-clearing: reads 0
    case reg::FIFO_R_W: fifo_push(value); return;
    case reg::CONFIG:
      if ((value & bit::DLPF_CFG_MASK) == 7) bank_.report(t, reg, value, RegisterErrorKind::reserved_bits_set);
      bank_.set(reg, value);
      update_clocking(t);
      return;
    case reg::INT_PIN_CFG:
      bank_.set(reg, value);
      drive_pin(t);  // a polarity change shows on the pin at once
      return;
    default: bank_.set(reg, value); return;
  }
}

void Mpu6050Model::write_pwr_mgmt_1(std::uint8_t value, hal::TimeNs t) {
  if ((value & bit::DEVICE_RESET) != 0) {
    power_on_reset(t);
    return;
  }
  const std::uint8_t clksel = value & bit::CLKSEL_MASK;
  if (clksel == 4 || clksel == 5) bank_.report(t, reg::PWR_MGMT_1, value, RegisterErrorKind::unmodelled_feature);
  if (clksel == 6) bank_.report(t, reg::PWR_MGMT_1, value, RegisterErrorKind::reserved_bits_set);
  bank_.set(reg::PWR_MGMT_1, value);
  update_clocking(t);
}

void Mpu6050Model::write_user_ctrl(hal::TimeNs t, std::uint8_t value) {
  // The register map: FIFO_RESET "resets the FIFO buffer when set to 1 while FIFO_EN equals 0".
  // Set together with FIFO_EN the real chip keeps its FIFO, and so does the model.
  if ((value & bit::FIFO_RESET) != 0) {
    if ((value & bit::USER_FIFO_EN) == 0) fifo_clear();
    else bank_.report(t, reg::USER_CTRL, value, RegisterErrorKind::ignored_write);
  }
  if ((value & bit::SIG_COND_RESET) != 0) {
    signal_path_reset(bit::GYRO_RESET | bit::ACCEL_RESET | bit::TEMP_RESET);
    for (std::uint8_t r = reg::ACCEL_XOUT_H; r <= reg::GYRO_ZOUT_L; ++r) bank_.set(r, 0);
  }
  bank_.set(reg::USER_CTRL,
            static_cast<std::uint8_t>(value & ~(bit::FIFO_RESET | bit::I2C_MST_RESET | bit::SIG_COND_RESET)));
}

void Mpu6050Model::signal_path_reset(std::uint8_t paths) {
  if ((paths & bit::GYRO_RESET) != 0) {
    gyro_dlpf_.reset();
    ideal_gyro_dlpf_.reset();
  }
  if ((paths & bit::ACCEL_RESET) != 0) {
    accel_dlpf_.reset();
    ideal_accel_dlpf_.reset();
    accel_subsamples_ = 0;
    accel_sum_.setZero();
    ideal_accel_sum_.setZero();
  }
  bank_.set(reg::SIGNAL_PATH_RESET, 0);
}

void Mpu6050Model::flip_register_bits(std::uint8_t reg, std::uint8_t mask, hal::TimeNs t) {
  bank_.set(reg, static_cast<std::uint8_t>(bank_.get(reg) ^ mask));
  // Clocking and filters follow their registers at once, as the die's logic does.
  if (reg == reg::CONFIG || reg == reg::PWR_MGMT_1 || reg == reg::SMPLRT_DIV) update_clocking(t);
  if (reg == reg::INT_PIN_CFG) drive_pin(t);
}

void Mpu6050Model::power_on_reset(hal::TimeNs t) {
  bank_.reset_to_defaults();
  pointer_ = 0;
  fifo_clear();
  fifo_last_read_ = 0;
  fifo_count_latched_ = 0;
  pulse_end_ = kNever;
  int_asserted_ = false;
  have_accel_ = false;
  have_ideal_ = false;
  gyro_dlpf_.reset();
  accel_dlpf_.reset();
  ideal_gyro_dlpf_.reset();
  ideal_accel_dlpf_.reset();
  ideal_output_.reset();
  update_clocking(t);
  drive_pin(t);
}

// ---- sample clock and signal chain ----------------------------------------------------------

double Mpu6050Model::internal_rate_hz() const {
  return (eight_khz_ ? 8000.0 : 1000.0) * (1.0 + config_.clock_frequency_error);
}

double Mpu6050Model::output_rate_hz() const {
  return internal_rate_hz() / (1.0 + static_cast<double>(bank_.get(reg::SMPLRT_DIV)));
}

void Mpu6050Model::configure_filters() {
  const std::uint8_t cfg = bank_.get(reg::CONFIG) & bit::DLPF_CFG_MASK;
  const std::size_t index = cfg == 7 ? 0 : cfg;
  eight_khz_ = cfg == 0 || cfg == 7;
  gyro_dlpf_.configure(kGyroDlpf[index], internal_rate_hz());
  accel_dlpf_.configure(kAccelDlpf[index], 1000.0 * (1.0 + config_.clock_frequency_error));
  ideal_gyro_dlpf_.configure(kGyroDlpf[index], internal_rate_hz());
  ideal_accel_dlpf_.configure(kAccelDlpf[index], 1000.0 * (1.0 + config_.clock_frequency_error));
}

void Mpu6050Model::update_clocking(hal::TimeNs t) {
  const std::uint8_t pwr = bank_.get(reg::PWR_MGMT_1);
  const bool should_run = (pwr & bit::SLEEP) == 0 && (pwr & bit::CLKSEL_MASK) != bit::CLKSEL_STOP;
  const bool was_eight_khz = eight_khz_;
  configure_filters();
  const double period_ns = 1e9 / internal_rate_hz();
  // On the common grid the first tick is the first grid instant at or after `start`.
  const auto start_on_grid = [&](hal::TimeNs start) {
    tick_origin_ = 0;
    tick_index_ = static_cast<std::int64_t>(std::ceil(static_cast<double>(start) / period_ns));
    next_tick_ = static_cast<hal::TimeNs>(std::llround(static_cast<double>(tick_index_) * period_ns));
  };
  if (should_run && !running_) {
    tick_origin_ = t + config_.startup_time;
    tick_index_ = 0;
    next_tick_ = tick_origin_;
    if (config_.sample_grid_from_zero) start_on_grid(t + config_.startup_time);
    ticks_since_output_ = 0;
    accel_subsamples_ = 0;
    accel_sum_.setZero();
  } else if (should_run && was_eight_khz != eight_khz_) {
    // The gyro rate changed: the new clock phase starts now.
    tick_origin_ = t;
    tick_index_ = 0;
    next_tick_ = t;
    if (config_.sample_grid_from_zero) start_on_grid(t);
    accel_subsamples_ = 0;
    accel_sum_.setZero();
  }
  running_ = should_run;
  if (!running_) next_tick_ = kNever;
  tick_period_ns_ = period_ns;
}

hal::TimeNs Mpu6050Model::next_event_time() const { return std::min(next_tick_, pulse_end_); }

void Mpu6050Model::run_event(hal::TimeNs t) {
  if (pulse_end_ <= t) {
    pulse_end_ = kNever;
    int_asserted_ = false;
    drive_pin(t);
  }
  if (next_tick_ <= t) {
    tick(t);
    ++tick_index_;
    next_tick_ = tick_origin_ + static_cast<hal::TimeNs>(std::llround(static_cast<double>(tick_index_) * tick_period_ns_));
  }
}

void Mpu6050Model::tick(hal::TimeNs t) {
  const double dt_s = tick_period_ns_ * 1e-9;
  const ImuAnalog analog = source_.sample(config_.sensor, t, dt_s);
  const std::optional<ImuInput> input = source_.true_input(config_.sensor);
  gyro_radps_ = gyro_dlpf_.step(analog.gyro_radps);
  if (input) {
    ideal_.gyro_radps = ideal_gyro_dlpf_.step(input->gyro_radps);
    ideal_accel_sum_ += input->accel_mps2;
  }
  // The accelerometer runs at 1 kHz: at 8 kHz the gyro ticks are averaged in eights, which also
  // keeps the white-noise density right for the longer accel interval.
  accel_sum_ += analog.accel_mps2;
  const int accel_ratio = eight_khz_ ? 8 : 1;
  ++accel_subsamples_;
  const bool accel_due = config_.sample_grid_from_zero ? (tick_index_ + 1) % accel_ratio == 0
                                                       : accel_subsamples_ >= accel_ratio;
  if (accel_due) {
    accel_mps2_ = accel_dlpf_.step(accel_sum_ / static_cast<double>(accel_subsamples_));
    if (input) {
      ideal_.accel_mps2 = ideal_accel_dlpf_.step(ideal_accel_sum_ / static_cast<double>(accel_subsamples_));
      have_ideal_ = true;
    }
    accel_sum_.setZero();
    ideal_accel_sum_.setZero();
    accel_subsamples_ = 0;
    have_accel_ = true;
  }
  if ((bank_.get(reg::PWR_MGMT_1) & bit::TEMP_DIS) == 0) temp_c_ = analog.temp_c;
  const std::int64_t divider = 1 + static_cast<std::int64_t>(bank_.get(reg::SMPLRT_DIV));
  const bool output_due = config_.sample_grid_from_zero ? tick_index_ % divider == 0
                                                        : ++ticks_since_output_ > bank_.get(reg::SMPLRT_DIV);
  if (output_due) {
    ticks_since_output_ = 0;
    if (have_accel_) output_sample(t);
  }
}

std::size_t Mpu6050Model::encode_frame(std::array<std::uint8_t, 14>& frame) const {
  const std::uint8_t afs = (bank_.get(reg::ACCEL_CONFIG) & bit::FS_SEL_MASK) >> bit::FS_SEL_SHIFT;
  const std::uint8_t fs = (bank_.get(reg::GYRO_CONFIG) & bit::FS_SEL_MASK) >> bit::FS_SEL_SHIFT;
  const double accel_scale = kAccelLsbPerG[afs] / kStandardGravity;
  const double gyro_scale = kGyroLsbPerDps[fs] * kRadToDeg;
  for (int i = 0; i < 3; ++i) {
    put_be16(&frame[static_cast<std::size_t>(2 * i)], quantize(accel_mps2_[i] * accel_scale));
    put_be16(&frame[static_cast<std::size_t>(8 + 2 * i)], quantize(gyro_radps_[i] * gyro_scale));
  }
  put_be16(&frame[6], quantize((temp_c_ - kTempOffsetC) * kTempLsbPerC));
  return frame.size();
}

void Mpu6050Model::output_sample(hal::TimeNs t) {
  ++output_samples_;
  if (t >= stuck_until_) {
    std::array<std::uint8_t, 14> frame{};
    encode_frame(frame);
    if (have_ideal_) ideal_output_ = ideal_;
    const bool temp_enabled = (bank_.get(reg::PWR_MGMT_1) & bit::TEMP_DIS) == 0;
    for (std::uint8_t i = 0; i < 14; ++i) {
      const auto r = static_cast<std::uint8_t>(reg::ACCEL_XOUT_H + i);
      if (temp_enabled || (r != reg::TEMP_OUT_H && r != reg::TEMP_OUT_L)) bank_.set(r, frame[i]);
    }
    if ((bank_.get(reg::USER_CTRL) & bit::USER_FIFO_EN) != 0 && fifo_frame_bytes() > 0) {
      // Register-number order: accel xyz, temp, gyro x, y, z (FIFO_R_W description).
      const std::uint8_t en = bank_.get(reg::FIFO_EN);
      const std::uint64_t before = fifo_overflows_;
      if ((en & bit::ACCEL_FIFO_EN) != 0) for (std::size_t i = 0; i < 6; ++i) fifo_push(frame[i]);
      if ((en & bit::TEMP_FIFO_EN) != 0) for (std::size_t i = 6; i < 8; ++i) fifo_push(frame[i]);
      if ((en & bit::XG_FIFO_EN) != 0) for (std::size_t i = 8; i < 10; ++i) fifo_push(frame[i]);
      if ((en & bit::YG_FIFO_EN) != 0) for (std::size_t i = 10; i < 12; ++i) fifo_push(frame[i]);
      if ((en & bit::ZG_FIFO_EN) != 0) for (std::size_t i = 12; i < 14; ++i) fifo_push(frame[i]);
      if (fifo_overflows_ != before) raise_interrupt(bit::FIFO_OFLOW, t);
    }
  }
  raise_interrupt(bit::DATA_RDY, t);
  if (sample_listener_) sample_listener_(t);
}

// ---- FIFO -----------------------------------------------------------------------------------

std::size_t Mpu6050Model::fifo_frame_bytes() const {
  const std::uint8_t en = bank_.get(reg::FIFO_EN);
  std::size_t bytes = 0;
  if ((en & bit::ACCEL_FIFO_EN) != 0) bytes += 6;
  if ((en & bit::TEMP_FIFO_EN) != 0) bytes += 2;
  for (std::uint8_t g : {bit::XG_FIFO_EN, bit::YG_FIFO_EN, bit::ZG_FIFO_EN}) {
    if ((en & g) != 0) bytes += 2;
  }
  return bytes;  // slave bits add nothing: no auxiliary sensors are configured
}

void Mpu6050Model::fifo_push(std::uint8_t byte) {
  if (fifo_count_ == kFifoBytes) {
    // Overflow drops the oldest byte, so a reader loses frame alignment, as on the real part.
    fifo_head_ = (fifo_head_ + 1) % kFifoBytes;
    --fifo_count_;
    ++fifo_overflows_;
  }
  fifo_[(fifo_head_ + fifo_count_) % kFifoBytes] = byte;
  ++fifo_count_;
}

std::uint8_t Mpu6050Model::fifo_pop() {
  // Empty FIFO: the register map says the last byte read is returned until new data arrives.
  if (fifo_count_ == 0) return fifo_last_read_;
  fifo_last_read_ = fifo_[fifo_head_];
  fifo_head_ = (fifo_head_ + 1) % kFifoBytes;
  --fifo_count_;
  return fifo_last_read_;
}

void Mpu6050Model::fifo_clear() {
  fifo_head_ = 0;
  fifo_count_ = 0;
}

void Mpu6050Model::force_fifo_overflow(hal::TimeNs t) {
  const std::size_t frame_bytes = fifo_frame_bytes();
  std::array<std::uint8_t, 14> frame{};
  encode_frame(frame);
  const std::uint64_t before = fifo_overflows_;
  if (frame_bytes > 0) {
    while (fifo_overflows_ == before) {
      for (std::size_t i = 0; i < frame_bytes; ++i) fifo_push(frame[i]);
    }
  } else {
    ++fifo_overflows_;
  }
  raise_interrupt(bit::FIFO_OFLOW, t);
}

// ---- interrupt ------------------------------------------------------------------------------

void Mpu6050Model::raise_interrupt(std::uint8_t status_bits, hal::TimeNs t) {
  // Status bits record the event whether or not it is enabled; only enabled ones reach the pin.
  bank_.set(reg::INT_STATUS, static_cast<std::uint8_t>(bank_.get(reg::INT_STATUS) | status_bits));
  if ((bank_.get(reg::INT_ENABLE) & status_bits) == 0) return;
  int_asserted_ = true;
  if ((bank_.get(reg::INT_PIN_CFG) & bit::LATCH_INT_EN) == 0) pulse_end_ = t + config_.int_pulse_width;
  drive_pin(t);
}

void Mpu6050Model::clear_interrupt_status(hal::TimeNs t) {
  bank_.set(reg::INT_STATUS, 0);
  if ((bank_.get(reg::INT_PIN_CFG) & bit::LATCH_INT_EN) != 0 && int_asserted_) {
    int_asserted_ = false;
    drive_pin(t);
  }
}

void Mpu6050Model::drive_pin(hal::TimeNs t) {
  if (int_line_ == nullptr) return;
  const bool active_low = (bank_.get(reg::INT_PIN_CFG) & bit::INT_LEVEL) != 0;
  int_line_->drive(int_asserted_ != active_low, t);
}

}  // namespace driftless::sim
