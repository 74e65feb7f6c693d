#pragma once
// MPU-6050 on an I2C bus, driven from a bare-metal style superloop: poll() never blocks, advances
// the bring-up state machine one timed step at a time, and once running returns the samples the
// chip holds now. All storage is inside the object; nothing is allocated after construction.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "driftless/drivers/mpu6050_registers.hpp"
#include "driftless/drivers/mpu6050_types.hpp"
#include "driftless/hal/clock.hpp"
#include "driftless/hal/i2c_bus.hpp"

namespace driftless::drv {

// One row of the configuration table: after configure, every set bit must read 1 and every
// clear bit 0. Bits in neither mask are not checked.
struct RegisterSetting {
  mpu6050::Register reg;
  std::uint8_t set_bits;
  std::uint8_t clear_bits;
};

constexpr std::size_t kMpu6050RegisterCount = 10;
using Mpu6050RegisterTable = std::array<RegisterSetting, kMpu6050RegisterCount>;

// The table for a configuration; also what the tests compare the chip's registers against.
Mpu6050RegisterTable mpu6050_register_table(const Mpu6050Config& config);

class Mpu6050 {
 public:
  struct PollResult {
    std::size_t samples = 0;             // written to the front of the caller's buffer
    Mpu6050Fault fault = Mpu6050Fault::none;  // what went wrong during this call, if anything
    bool more_available = false;         // the FIFO held more than the buffer could take
  };

  Mpu6050(hal::I2cBus& bus, hal::MonotonicClock& clock, const Mpu6050Config& config);

  // Non-blocking. Advances bring-up when a wait has elapsed; when running, reads what the chip
  // holds (at most out.size() samples, the rest stays in the FIFO for the next call).
  PollResult poll(std::span<ImuSample> out);

  // Start-up helper: advances the state machine and sleeps on the clock between steps until the
  // driver is running or `timeout` has elapsed. Returns whether it is running.
  bool bring_up(hal::TimeNs timeout);

  // Forces a re-initialisation from identify on the next poll().
  void request_reset();

  Mpu6050State state() const { return state_; }
  Mpu6050Fault last_fault() const { return last_fault_; }
  const Mpu6050Counters& counters() const { return counters_; }
  const Mpu6050Scales& scales() const { return scales_; }
  const Mpu6050Config& config() const { return config_; }
  const Mpu6050RegisterTable& register_table() const { return table_; }
  std::uint8_t last_who_am_i() const { return last_who_am_i_; }
  // The chip's data stopped moving (stuck_sample_limit repeats, or as many periods without a
  // sample), and has not moved since; it stays set through a re-initialisation.
  bool data_frozen() const { return frozen_; }
  std::size_t record_bytes() const;  // bytes per FIFO record (12 or 14), or per data-ready burst (15)
  hal::TimeNs next_step_time() const { return deadline_; }  // when bring-up next wants to run

 private:
  void advance();
  void step(hal::TimeNs now);
  void step_identify(hal::TimeNs now);
  void step_reset(hal::TimeNs now);
  void step_wait_for_reset(hal::TimeNs now);
  void step_configure(hal::TimeNs now);
  void enter_running(hal::TimeNs now);
  void fail(Mpu6050Fault fault, hal::TimeNs now);

  PollResult read_running(std::span<ImuSample> out, hal::TimeNs now);
  PollResult read_fifo(std::span<ImuSample> out, hal::TimeNs now);
  PollResult read_data_ready(std::span<ImuSample> out, hal::TimeNs now);
  Mpu6050Fault check_next_register();
  PollResult read_failed(Mpu6050Fault fault, hal::TimeNs now);
  PollResult fifo_broken(Mpu6050Fault fault, hal::TimeNs now);
  PollResult no_new_data(hal::TimeNs now);
  bool repeats_previous(std::span<const std::uint8_t> record, hal::TimeNs now);
  PollResult judge_freeze(PollResult result, hal::TimeNs now);

  // Bus access; each returns the fault class of a failed transfer (none on success).
  Mpu6050Fault write(mpu6050::Register r, std::uint8_t value);
  Mpu6050Fault read(mpu6050::Register r, std::span<std::uint8_t> out);
  Mpu6050Fault read_fifo_bytes(std::span<std::uint8_t> out);
  Mpu6050Fault account(hal::I2cStatus status);
  Mpu6050Fault flush_fifo();

  ImuSample decode(const std::uint8_t* accel, const std::uint8_t* temp, const std::uint8_t* gyro,
                   hal::TimeNs timestamp) const;

  hal::I2cBus& bus_;
  hal::MonotonicClock& clock_;
  Mpu6050Config config_;
  Mpu6050RegisterTable table_;
  Mpu6050State state_ = Mpu6050State::identify;
  Mpu6050Fault last_fault_ = Mpu6050Fault::none;
  Mpu6050Fault fault_this_call_ = Mpu6050Fault::none;
  Mpu6050Counters counters_;
  Mpu6050Scales scales_;
  std::uint8_t last_who_am_i_ = 0;

  hal::TimeNs deadline_ = 0;
  hal::TimeNs reset_started_ = 0;
  hal::TimeNs backoff_ = 0;
  hal::TimeNs running_since_ = 0;
  hal::TimeNs next_health_check_ = 0;
  std::size_t next_checked_ = 0;  // index into table_, then WHO_AM_I, then INT_STATUS (FIFO mode)
  std::uint32_t consecutive_read_failures_ = 0;

  std::array<std::uint8_t, sizeof(mpu6050::FifoRecordWithTemp)> previous_record_{};
  bool have_previous_ = false;
  std::uint32_t identical_run_ = 0;
  bool frozen_ = false;
  hal::TimeNs last_new_data_ = 0;
  // When the chip last held no sample the driver had not read (FIFO drained, DATA_RDY cleared):
  // every sample read later was taken after it. 0 while not known.
  hal::TimeNs emptied_at_ = 0;

  std::array<std::uint8_t, mpu6050::kFifoSizeBytes> fifo_bytes_{};
};

}  // namespace driftless::drv
