// MPU-6050 while running: FIFO draining, data-ready bursts, the periodic register check, and
// the failure handling that goes with them.
#include <algorithm>
#include <cstddef>

#include "driftless/drivers/mpu6050.hpp"

namespace driftless::drv {

using namespace mpu6050;

namespace {
std::int16_t be16(const std::uint8_t* p) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((p[0] << 8) | p[1]));
}

constexpr std::size_t kAccelOffset = offsetof(FifoRecordWithTemp, ACCEL_XOUT_H);
constexpr std::size_t kTempOffset = offsetof(FifoRecordWithTemp, TEMP_OUT_H);
constexpr std::size_t kGyroOffsetWithTemp = offsetof(FifoRecordWithTemp, GYRO_XOUT_H);
constexpr std::size_t kGyroOffsetNoTemp = offsetof(FifoRecord, GYRO_XOUT_H);
constexpr std::size_t kBurstRecordOffset = offsetof(DataReadyBurst, out);
}  // namespace

ImuSample Mpu6050::decode(const std::uint8_t* accel, const std::uint8_t* temp, const std::uint8_t* gyro,
                          hal::TimeNs timestamp) const {
  ImuSample s;
  s.timestamp = timestamp;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    s.accel_mps2[axis] = be16(accel + 2 * axis) * scales_.accel_mps2_per_lsb;
    s.gyro_radps[axis] = be16(gyro + 2 * axis) * scales_.gyro_radps_per_lsb;
  }
  if (temp != nullptr) {
    s.temp_c = be16(temp) / kTempLsbPerDegC + kTempOffsetDegC;
    s.temp_valid = true;
  }
  return s;
}

Mpu6050::PollResult Mpu6050::read_running(std::span<ImuSample> out, hal::TimeNs now) {
  if (now >= next_health_check_) {
    next_health_check_ = now + config_.health_check_interval;
    const Mpu6050Fault f = check_next_register();
    if (f == Mpu6050Fault::config_mismatch || f == Mpu6050Fault::whoami_mismatch) {
      ++(f == Mpu6050Fault::config_mismatch ? counters_.config_mismatches : counters_.whoami_mismatches);
      fail(f, now);
      return {0, f, false};
    }
    if (f == Mpu6050Fault::fifo_overflow) {
      ++counters_.fifo_overflows;
      return fifo_broken(f, now);
    }
    if (f != Mpu6050Fault::none) return read_failed(f, now);
  }
  if (out.empty()) return {0, Mpu6050Fault::buffer_too_small, true};
  return config_.mode == ReadMode::fifo ? read_fifo(out, now) : read_data_ready(out, now);
}

// One register per call keeps the check's bus cost to one short read per interval. The rotation
// also visits WHO_AM_I (another chip answering at this address after a swap or a bus fault makes
// everything it returns meaningless) and, in FIFO mode, INT_STATUS for a FIFO_OFLOW the count
// alone might not show.
Mpu6050Fault Mpu6050::check_next_register() {
  const std::size_t slots = table_.size() + 1 + (config_.mode == ReadMode::fifo ? 1 : 0);
  const std::size_t index = next_checked_;
  next_checked_ = (next_checked_ + 1) % slots;
  std::uint8_t value = 0;
  if (index == table_.size()) {
    if (const Mpu6050Fault f = read(Register::WHO_AM_I, std::span(&value, 1)); f != Mpu6050Fault::none) return f;
    last_who_am_i_ = value;
    return value == kWhoAmI ? Mpu6050Fault::none : Mpu6050Fault::whoami_mismatch;
  }
  if (index == table_.size() + 1) {
    if (const Mpu6050Fault f = read(Register::INT_STATUS, std::span(&value, 1)); f != Mpu6050Fault::none) return f;
    return (value & INT_STATUS_BIT::FIFO_OFLOW_INT) != 0 ? Mpu6050Fault::fifo_overflow : Mpu6050Fault::none;
  }
  const RegisterSetting& s = table_[index];
  if (const Mpu6050Fault f = read(s.reg, std::span(&value, 1)); f != Mpu6050Fault::none) return f;
  const bool matches = (value & s.set_bits) == s.set_bits && (value & s.clear_bits) == 0;
  return matches ? Mpu6050Fault::none : Mpu6050Fault::config_mismatch;
}

Mpu6050::PollResult Mpu6050::read_fifo(std::span<ImuSample> out, hal::TimeNs now) {
  const hal::TimeNs counted_at = clock_.now();  // the count is latched when this read starts
  std::array<std::uint8_t, 2> count_bytes{};
  if (const Mpu6050Fault f = read(Register::FIFO_COUNTH, count_bytes); f != Mpu6050Fault::none) {
    return read_failed(f, now);
  }
  const hal::TimeNs count_latched_by = clock_.now();
  const auto count = static_cast<std::size_t>((count_bytes[0] << 8) | count_bytes[1]);
  const std::size_t record = record_bytes();
  // A full FIFO has already dropped its oldest bytes, and not necessarily on a record boundary.
  if (count >= kFifoSizeBytes) {
    ++counters_.fifo_overflows;
    return fifo_broken(Mpu6050Fault::fifo_overflow, now);
  }
  if (count % record != 0) {
    ++counters_.fifo_misalignments;
    return fifo_broken(Mpu6050Fault::fifo_misaligned, now);
  }
  const std::size_t available = count / record;
  if (available == 0) {
    emptied_at_ = counted_at;
    return no_new_data(now);
  }

  const std::size_t n = std::min(available, out.size());
  if (const Mpu6050Fault f = read_fifo_bytes(std::span(fifo_bytes_.data(), n * record)); f != Mpu6050Fault::none) {
    return read_failed(f, now);
  }
  consecutive_read_failures_ = 0;

  const bool with_temp = config_.fifo_temperature;
  const std::size_t gyro_offset = with_temp ? kGyroOffsetWithTemp : kGyroOffsetNoTemp;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* r = fifo_bytes_.data() + i * record;
    // The newest record the count held was sampled before the count was latched, within one period
    // of it; older ones at whole periods before it.
    const std::size_t newer = available - 1 - i;
    const auto age = static_cast<hal::TimeNs>(newer) * scales_.sample_period;
    out[i] = decode(r + kAccelOffset, with_temp ? r + kTempOffset : nullptr, r + gyro_offset, counted_at - age);
    out[i].read_at = counted_at;
    out[i].latched_by = count_latched_by;
    out[i].newer_records = static_cast<std::uint32_t>(newer);
    // No lower bound from FIFO reads: the FIFO keeps every sample (an overflow is detected and
    // restarts the stamping; a frozen chip's repeats are stamped too), so the evenly spaced
    // estimate has no gap to cross, and the bound from the read that emptied it, with its rule for
    // lost samples, moved stamps by a period where none was lost (measured: flight, 10 calibrated
    // seeds, time to < 10 °/h 440 → 700 s with it; 440 s again without).
    out[i].not_before = 0;
    out[i].repeats_previous = repeats_previous(std::span(r, record), now);
  }
  if (n == available) emptied_at_ = counted_at;  // what stays behind came after the last drain
  counters_.samples += n;
  return judge_freeze({n, Mpu6050Fault::none, available > n}, now);
}

Mpu6050::PollResult Mpu6050::read_data_ready(std::span<ImuSample> out, hal::TimeNs now) {
  // The chip latches the registers when the burst starts, which can be a register check later
  // than `now`: the sample is stamped with that start, and was taken after the previous one.
  const hal::TimeNs burst_at = clock_.now();
  std::array<std::uint8_t, sizeof(DataReadyBurst)> burst{};
  if (const Mpu6050Fault f = read(Register::INT_STATUS, burst); f != Mpu6050Fault::none) {
    return read_failed(f, now);
  }
  const hal::TimeNs burst_latched_by = clock_.now();
  consecutive_read_failures_ = 0;
  const hal::TimeNs previous_emptied_at = emptied_at_;
  emptied_at_ = burst_at;  // reading INT_STATUS cleared DATA_RDY
  if ((burst[0] & INT_STATUS_BIT::DATA_RDY_INT) == 0) return no_new_data(now);
  const std::uint8_t* r = burst.data() + kBurstRecordOffset;
  out[0] = decode(r + kAccelOffset, r + kTempOffset, r + kGyroOffsetWithTemp, burst_at);
  out[0].not_before = previous_emptied_at;
  out[0].read_at = burst_at;
  out[0].latched_by = burst_latched_by;
  out[0].repeats_previous = repeats_previous(std::span(r, sizeof(FifoRecordWithTemp)), now);
  ++counters_.samples;
  return judge_freeze({1, Mpu6050Fault::none, false}, now);
}

// Noise moves some bit of some axis on every sample of a live chip; a record equal to the one
// before it is the output registers (or the FIFO) no longer updating.
bool Mpu6050::repeats_previous(std::span<const std::uint8_t> record, hal::TimeNs now) {
  const bool repeated = have_previous_ && std::equal(record.begin(), record.end(), previous_record_.begin());
  if (repeated) {
    ++identical_run_;
    return true;
  }
  identical_run_ = 1;
  last_new_data_ = now;
  std::copy(record.begin(), record.end(), previous_record_.begin());
  have_previous_ = true;
  frozen_ = false;  // the data moves again
  return false;
}

// A freeze is reported as soon as it is certain; only one that lasts stuck_timeout costs the
// chip a re-initialisation, so a short one is over as soon as the data moves.
Mpu6050::PollResult Mpu6050::judge_freeze(PollResult result, hal::TimeNs now) {
  const hal::TimeNs without_new_data = now - last_new_data_;
  const bool frozen = identical_run_ >= config_.stuck_sample_limit ||
                      without_new_data > static_cast<hal::TimeNs>(config_.stuck_sample_limit) * scales_.sample_period;
  if (!frozen) return result;
  if (!frozen_) ++counters_.stuck_data;
  frozen_ = true;
  last_fault_ = Mpu6050Fault::stuck_data;
  result.fault = Mpu6050Fault::stuck_data;
  if (without_new_data > config_.stuck_timeout) {
    fail(Mpu6050Fault::stuck_data, now);
    result.more_available = false;
  }
  return result;
}

Mpu6050::PollResult Mpu6050::no_new_data(hal::TimeNs now) { return judge_freeze({0, Mpu6050Fault::none, false}, now); }

// As the Linux driver does, any failed read empties the FIFO: a read that broke off part-way
// leaves the stream at an unknown record boundary. Persistent failures re-initialise the chip.
Mpu6050::PollResult Mpu6050::read_failed(Mpu6050Fault fault, hal::TimeNs now) {
  ++consecutive_read_failures_;
  if (consecutive_read_failures_ >= config_.consecutive_read_failures_before_reset) {
    fail(fault, now);
    return {0, fault, false};
  }
  if (config_.mode == ReadMode::fifo) {
    ++counters_.fifo_flushes;
    emptied_at_ = clock_.now();
    flush_fifo();
  }
  last_fault_ = fault;
  return {0, fault, false};
}

// Overflow or lost alignment: the FIFO contents cannot be trusted, so start it again. Reading
// INT_STATUS afterwards clears the FIFO_OFLOW_INT this event raised, so it is counted once.
Mpu6050::PollResult Mpu6050::fifo_broken(Mpu6050Fault fault, hal::TimeNs now) {
  ++counters_.fifo_flushes;
  last_fault_ = fault;
  // A FIFO with bytes in it is a chip that produces data; the stuck-data clock starts again
  // rather than blaming the chip for a caller that polled too late.
  last_new_data_ = now;
  emptied_at_ = clock_.now();
  Mpu6050Fault f = flush_fifo();
  std::uint8_t status = 0;
  if (f == Mpu6050Fault::none) f = read(Register::INT_STATUS, std::span(&status, 1));
  if (f != Mpu6050Fault::none) ++consecutive_read_failures_;
  return {0, fault, false};
}

}  // namespace driftless::drv
