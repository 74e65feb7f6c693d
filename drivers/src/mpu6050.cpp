// MPU-6050 bring-up state machine and register table. Sample reading is in mpu6050_read.cpp.
#include "driftless/drivers/mpu6050.hpp"

#include <algorithm>

namespace driftless::drv {

using namespace mpu6050;

Mpu6050RegisterTable mpu6050_register_table(const Mpu6050Config& config) {
  const bool fifo = config.mode == ReadMode::fifo;
  const auto dlpf = static_cast<std::uint8_t>(config.dlpf);
  const auto fs_sel = static_cast<std::uint8_t>(static_cast<std::uint8_t>(config.gyro_range)
                                                << GYRO_CONFIG_BIT::FS_SEL_SHIFT);
  const auto afs_sel = static_cast<std::uint8_t>(static_cast<std::uint8_t>(config.accel_range)
                                                 << ACCEL_CONFIG_BIT::AFS_SEL_SHIFT);
  const auto complement = [](std::uint8_t owned, std::uint8_t set) {
    return static_cast<std::uint8_t>(owned & ~set);
  };

  std::uint8_t fifo_sources = 0;
  if (fifo) {
    fifo_sources = FIFO_EN_BIT::XG_FIFO_EN | FIFO_EN_BIT::YG_FIFO_EN | FIFO_EN_BIT::ZG_FIFO_EN |
                   FIFO_EN_BIT::ACCEL_FIFO_EN;
    if (config.fifo_temperature) fifo_sources |= FIFO_EN_BIT::TEMP_FIFO_EN;
  }
  const std::uint8_t interrupts =
      fifo ? (INT_ENABLE_BIT::DATA_RDY_EN | INT_ENABLE_BIT::FIFO_OFLOW_EN) : INT_ENABLE_BIT::DATA_RDY_EN;
  const std::uint8_t user_ctrl = fifo ? USER_CTRL_BIT::FIFO_EN : 0;

  // Order matters for configure: wake and clock first, the FIFO plumbing last.
  return {{
      {Register::PWR_MGMT_1, PWR_MGMT_1_BIT::CLKSEL_PLL_GYRO_X,
       complement(PWR_MGMT_1_BIT::DEVICE_RESET | PWR_MGMT_1_BIT::SLEEP | PWR_MGMT_1_BIT::CYCLE |
                      PWR_MGMT_1_BIT::TEMP_DIS | PWR_MGMT_1_BIT::CLKSEL_MASK,
                  PWR_MGMT_1_BIT::CLKSEL_PLL_GYRO_X)},
      {Register::PWR_MGMT_2, 0x00, 0xFF},  // no axis in standby, no low-power wake-ups
      {Register::SMPLRT_DIV, config.sample_rate_divider, complement(0xFF, config.sample_rate_divider)},
      {Register::CONFIG, dlpf, complement(CONFIG_BIT::DLPF_CFG_MASK | CONFIG_BIT::EXT_SYNC_SET_MASK, dlpf)},
      {Register::GYRO_CONFIG, fs_sel,
       complement(GYRO_CONFIG_BIT::XG_ST | GYRO_CONFIG_BIT::YG_ST | GYRO_CONFIG_BIT::ZG_ST |
                      GYRO_CONFIG_BIT::FS_SEL_MASK,
                  fs_sel)},
      {Register::ACCEL_CONFIG, afs_sel,
       complement(ACCEL_CONFIG_BIT::XA_ST | ACCEL_CONFIG_BIT::YA_ST | ACCEL_CONFIG_BIT::ZA_ST |
                      ACCEL_CONFIG_BIT::AFS_SEL_MASK | ACCEL_CONFIG_BIT::ACCEL_HPF_MASK,
                  afs_sel)},
      // INT: active high, push-pull, 50 us pulse per event; status bits clear only when
      // INT_STATUS itself is read, so a FIFO_COUNT read cannot hide an overflow.
      {Register::INT_PIN_CFG, 0x00,
       INT_PIN_CFG_BIT::INT_LEVEL | INT_PIN_CFG_BIT::INT_OPEN | INT_PIN_CFG_BIT::LATCH_INT_EN |
           INT_PIN_CFG_BIT::INT_RD_CLEAR | INT_PIN_CFG_BIT::FSYNC_INT_EN | INT_PIN_CFG_BIT::I2C_BYPASS_EN},
      {Register::INT_ENABLE, interrupts,
       complement(INT_ENABLE_BIT::DATA_RDY_EN | INT_ENABLE_BIT::FIFO_OFLOW_EN | INT_ENABLE_BIT::I2C_MST_INT_EN,
                  interrupts)},
      {Register::FIFO_EN, fifo_sources, complement(0xFF, fifo_sources)},
      {Register::USER_CTRL, user_ctrl,
       complement(USER_CTRL_BIT::FIFO_EN | USER_CTRL_BIT::I2C_MST_EN | USER_CTRL_BIT::I2C_IF_DIS |
                      USER_CTRL_BIT::FIFO_RESET | USER_CTRL_BIT::I2C_MST_RESET | USER_CTRL_BIT::SIG_COND_RESET,
                  user_ctrl)},
  }};
}

namespace {
bool config_valid(const Mpu6050Config& c) {
  return (c.address == kAddressAd0Low || c.address == kAddressAd0High) && c.stuck_sample_limit > 0 &&
         c.stuck_timeout > 0 && c.health_check_interval > 0 &&
         c.consecutive_read_failures_before_reset > 0 && c.reset_timeout > 0 && c.backoff_initial > 0 &&
         c.backoff_max >= c.backoff_initial && static_cast<std::uint8_t>(c.dlpf) <= 6 &&
         static_cast<std::uint8_t>(c.gyro_range) <= 3 && static_cast<std::uint8_t>(c.accel_range) <= 3;
}

// Poll interval while DEVICE_RESET is in progress: short against the 100 ms budget, long
// enough not to flood the bus.
constexpr hal::TimeNs kResetPollInterval = 1'000'000;
// A run this long without a fault proves the retry worked; the back-off starts small again.
constexpr hal::TimeNs kStableRunTime = 1'000'000'000;
// Bring-up steps that need no wait run back to back within one poll(), at most this many.
constexpr int kMaxStepsPerPoll = 8;
}  // namespace

Mpu6050::Mpu6050(hal::I2cBus& bus, hal::MonotonicClock& clock, const Mpu6050Config& config)
    : bus_(bus), clock_(clock), config_(config), table_(mpu6050_register_table(config)),
      backoff_(config.backoff_initial) {
  if (!config_valid(config_)) {
    state_ = Mpu6050State::disabled;
    last_fault_ = Mpu6050Fault::invalid_config;
  }
}

std::size_t Mpu6050::record_bytes() const {
  if (config_.mode == ReadMode::data_ready) return sizeof(DataReadyBurst);
  return config_.fifo_temperature ? sizeof(FifoRecordWithTemp) : sizeof(FifoRecord);
}

void Mpu6050::request_reset() {
  if (state_ == Mpu6050State::disabled) return;
  state_ = Mpu6050State::identify;
  deadline_ = 0;
}

Mpu6050::PollResult Mpu6050::poll(std::span<ImuSample> out) {
  const hal::TimeNs now = clock_.now();
  if (state_ == Mpu6050State::disabled) return {0, Mpu6050Fault::invalid_config, false};
  if (state_ != Mpu6050State::running) {
    fault_this_call_ = Mpu6050Fault::none;
    advance();
    return {0, fault_this_call_, false};
  }
  return read_running(out, now);
}

bool Mpu6050::bring_up(hal::TimeNs timeout) {
  if (state_ == Mpu6050State::disabled) return false;
  const hal::TimeNs end = clock_.now() + timeout;
  while (true) {
    advance();
    if (state_ == Mpu6050State::running) return true;
    if (clock_.now() >= end) return false;
    clock_.sleep_until(std::min(deadline_, end));
  }
}

// Each step reads the clock afresh: bus transfers take time, and a wait must be measured from
// the end of the transfer that started it.
void Mpu6050::advance() {
  for (int i = 0; i < kMaxStepsPerPoll && state_ != Mpu6050State::running; ++i) {
    const hal::TimeNs now = clock_.now();
    if (now < deadline_) break;
    step(now);
  }
}

void Mpu6050::step(hal::TimeNs now) {
  switch (state_) {
    case Mpu6050State::identify: step_identify(now); break;
    case Mpu6050State::reset: step_reset(now); break;
    case Mpu6050State::wait_for_reset: step_wait_for_reset(now); break;
    case Mpu6050State::settle: state_ = Mpu6050State::configure; break;
    case Mpu6050State::configure: step_configure(now); break;
    case Mpu6050State::backoff: state_ = Mpu6050State::identify; break;
    case Mpu6050State::running:
    case Mpu6050State::disabled: break;
  }
}

// Identify before reset: writing DEVICE_RESET into an unknown chip's register 0x6B could do
// anything (on a PCA9685 at the same address it is a reserved register).
void Mpu6050::step_identify(hal::TimeNs now) {
  std::uint8_t who = 0;
  if (const Mpu6050Fault f = read(Register::WHO_AM_I, std::span(&who, 1)); f != Mpu6050Fault::none) {
    fail(f, now);
    return;
  }
  last_who_am_i_ = who;
  if (who != kWhoAmI) {
    ++counters_.whoami_mismatches;
    fail(Mpu6050Fault::whoami_mismatch, now);
    return;
  }
  state_ = Mpu6050State::reset;
}

void Mpu6050::step_reset(hal::TimeNs now) {
  ++counters_.resets;
  if (const Mpu6050Fault f = write(Register::PWR_MGMT_1, PWR_MGMT_1_BIT::DEVICE_RESET); f != Mpu6050Fault::none) {
    fail(f, now);
    return;
  }
  reset_started_ = clock_.now();
  state_ = Mpu6050State::wait_for_reset;
  deadline_ = reset_started_ + kResetPollInterval;
}

void Mpu6050::step_wait_for_reset(hal::TimeNs now) {
  std::uint8_t pwr = 0;
  if (const Mpu6050Fault f = read(Register::PWR_MGMT_1, std::span(&pwr, 1)); f != Mpu6050Fault::none) {
    fail(f, now);
    return;
  }
  if ((pwr & PWR_MGMT_1_BIT::DEVICE_RESET) != 0) {
    if (now - reset_started_ >= config_.reset_timeout) {
      ++counters_.reset_timeouts;
      fail(Mpu6050Fault::reset_timeout, now);
    } else {
      deadline_ = now + kResetPollInterval;
    }
    return;
  }
  // Wake on the gyro PLL, then clear the analogue and digital signal paths so no pre-reset
  // sample survives into the first reads.
  Mpu6050Fault f = write(Register::PWR_MGMT_1, PWR_MGMT_1_BIT::CLKSEL_PLL_GYRO_X);
  if (f == Mpu6050Fault::none) {
    f = write(Register::SIGNAL_PATH_RESET, SIGNAL_PATH_RESET_BIT::GYRO_RESET | SIGNAL_PATH_RESET_BIT::ACCEL_RESET |
                                               SIGNAL_PATH_RESET_BIT::TEMP_RESET);
  }
  if (f != Mpu6050Fault::none) {
    fail(f, now);
    return;
  }
  state_ = Mpu6050State::settle;
  deadline_ = clock_.now() + config_.settle_time;
}

void Mpu6050::step_configure(hal::TimeNs now) {
  // Every table register is 0x00 after DEVICE_RESET except PWR_MGMT_1, and the table owns all
  // their meaningful bits, so writing set_bits whole needs no read-modify-write.
  for (const RegisterSetting& s : table_) {
    if (const Mpu6050Fault f = write(s.reg, s.set_bits); f != Mpu6050Fault::none) {
      fail(f, now);
      return;
    }
  }
  std::uint8_t gyro_config = 0, accel_config = 0, config = 0, smplrt_div = 0;
  for (const RegisterSetting& s : table_) {
    std::uint8_t value = 0;
    if (const Mpu6050Fault f = read(s.reg, std::span(&value, 1)); f != Mpu6050Fault::none) {
      fail(f, now);
      return;
    }
    if ((value & s.set_bits) != s.set_bits || (value & s.clear_bits) != 0) {
      ++counters_.config_mismatches;
      fail(Mpu6050Fault::config_mismatch, now);
      return;
    }
    if (s.reg == Register::GYRO_CONFIG) gyro_config = value;
    if (s.reg == Register::ACCEL_CONFIG) accel_config = value;
    if (s.reg == Register::CONFIG) config = value;
    if (s.reg == Register::SMPLRT_DIV) smplrt_div = value;
  }
  scales_ = scales_from_registers(gyro_config, accel_config, config, smplrt_div);
  enter_running(now);
}

void Mpu6050::enter_running(hal::TimeNs now) {
  // Start from an empty FIFO and clear status bits raised while configuring.
  if (config_.mode == ReadMode::fifo) {
    if (const Mpu6050Fault f = flush_fifo(); f != Mpu6050Fault::none) {
      fail(f, now);
      return;
    }
  }
  // Taken before the read that clears DATA_RDY: a sample the chip flags later came after it.
  const hal::TimeNs emptied_at = clock_.now();
  std::uint8_t status = 0;
  if (const Mpu6050Fault f = read(Register::INT_STATUS, std::span(&status, 1)); f != Mpu6050Fault::none) {
    fail(f, now);
    return;
  }
  now = clock_.now();
  emptied_at_ = emptied_at;
  state_ = Mpu6050State::running;
  running_since_ = now;
  next_health_check_ = now + config_.health_check_interval;
  next_checked_ = 0;
  consecutive_read_failures_ = 0;
  // The previous record is kept: a chip that comes back from a reset repeating it is still frozen.
  identical_run_ = 0;
  last_new_data_ = now;
}

void Mpu6050::fail(Mpu6050Fault fault, hal::TimeNs now) {
  last_fault_ = fault;
  fault_this_call_ = fault;
  if (state_ == Mpu6050State::running && now - running_since_ >= kStableRunTime) {
    backoff_ = config_.backoff_initial;
  }
  state_ = Mpu6050State::backoff;
  deadline_ = clock_.now() + backoff_;
  backoff_ = std::min(backoff_ * 2, config_.backoff_max);
}

Mpu6050Fault Mpu6050::account(hal::I2cStatus status) {
  ++counters_.bus_transactions;
  switch (status) {
    case hal::I2cStatus::ok: return Mpu6050Fault::none;
    case hal::I2cStatus::nack_address:
    case hal::I2cStatus::nack_data: ++counters_.bus_nacks; return Mpu6050Fault::bus_nack;
    case hal::I2cStatus::timeout:
    case hal::I2cStatus::bus_error:
    case hal::I2cStatus::unsupported: break;
  }
  ++counters_.bus_errors;
  return Mpu6050Fault::bus_error;
}

Mpu6050Fault Mpu6050::write(Register r, std::uint8_t value) {
  return account(hal::write_register(bus_, config_.address, reg(r), value));
}

// Reads consecutive registers, split to the adapter's read limit; the chip auto-increments.
Mpu6050Fault Mpu6050::read(Register r, std::span<std::uint8_t> out) {
  const std::size_t limit = bus_.capabilities().max_read_bytes;
  if (limit == 0) return account(hal::I2cStatus::unsupported);
  for (std::size_t offset = 0; offset < out.size(); offset += limit) {
    const std::size_t n = std::min(limit, out.size() - offset);
    const auto first = static_cast<std::uint8_t>(reg(r) + offset);
    if (const Mpu6050Fault f = account(hal::read_registers(bus_, config_.address, first, out.subspan(offset, n)));
        f != Mpu6050Fault::none) {
      return f;
    }
  }
  return Mpu6050Fault::none;
}

// FIFO_R_W does not auto-increment: every chunk reads from the same register, and the FIFO is
// a byte stream, so chunks need not end on record boundaries.
Mpu6050Fault Mpu6050::read_fifo_bytes(std::span<std::uint8_t> out) {
  const std::size_t limit = bus_.capabilities().max_read_bytes;
  if (limit == 0) return account(hal::I2cStatus::unsupported);
  for (std::size_t offset = 0; offset < out.size(); offset += limit) {
    const std::size_t n = std::min(limit, out.size() - offset);
    if (const Mpu6050Fault f = account(hal::read_registers(bus_, config_.address, reg(Register::FIFO_R_W),
                                                           out.subspan(offset, n)));
        f != Mpu6050Fault::none) {
      return f;
    }
  }
  return Mpu6050Fault::none;
}

// FIFO_RESET only acts while USER_CTRL.FIFO_EN is 0; one write clears FIFO_EN and sets
// FIFO_RESET together, the next re-enables. FIFO_RESET clears itself.
Mpu6050Fault Mpu6050::flush_fifo() {
  Mpu6050Fault f = write(Register::USER_CTRL, USER_CTRL_BIT::FIFO_RESET);
  if (f == Mpu6050Fault::none) f = write(Register::USER_CTRL, USER_CTRL_BIT::FIFO_EN);
  return f;
}

}  // namespace driftless::drv
