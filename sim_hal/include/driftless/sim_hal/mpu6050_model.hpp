#pragma once
// Register-level model of one InvenSense MPU-6050 on the simulated I2C bus.
//
// The die has its own sample clock (8 kHz gyro when DLPF_CFG is 0 or 7, else 1 kHz; accel
// 1 kHz), off nominal by a per-chip frequency error. At each internal tick it asks the physics
// (ImuSignalSource) for the analogue sensor output, runs the DLPF, and every (1 + SMPLRT_DIV)
// ticks quantizes into the output registers and the FIFO and raises DATA_RDY. Register
// semantics follow RM-MPU-6000A rev 4.2; every write the real part would not take as meant is
// recorded in errors().
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "driftless/sim_hal/imu_signal_source.hpp"
#include "driftless/sim_hal/mpu6050_dlpf.hpp"
#include "driftless/sim_hal/mpu6050_registers.hpp"
#include "driftless/sim_hal/register_bank.hpp"
#include "driftless/sim_hal/sim_gpio_line.hpp"
#include "driftless/sim_hal/sim_i2c_bus.hpp"
#include "driftless/sim_hal/virtual_clock.hpp"

namespace driftless::sim {

struct Mpu6050Config {
  int sensor = 0;                          // index passed to ImuSignalSource::sample
  double clock_frequency_error = 0.0;      // fractional: +1e-3 runs the sample clock 0.1 % fast
  hal::TimeNs startup_time = 30'000'000;   // wake to first sample (gyro start-up, PS-MPU-6000A: 30 ms)
  hal::TimeNs int_pulse_width = 50'000;    // INT pulse when LATCH_INT_EN = 0 (50 µs)
  // Experiment switch (no real part does this): the internal ticks lie on the grid k·period from
  // t = 0 instead of starting when the chip wakes, and the output and accelerometer decimation
  // count on that grid's index. Two chips with this and the same clock_frequency_error sample at
  // exactly the same instants.
  bool sample_grid_from_zero = false;
};

class Mpu6050Model final : public SimI2cDevice, public ClockedDevice {
 public:
  Mpu6050Model(ImuSignalSource& source, Mpu6050Config config);

  hal::I2cStatus on_transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx,
                             hal::TimeNs t) override;
  hal::TimeNs next_event_time() const override;
  void run_event(hal::TimeNs t) override;

  // The INT pin; nullptr leaves it unconnected.
  void connect_interrupt(SimGpioLine* line);
  // Called at every output sample instant, after the registers were updated.
  void set_sample_listener(std::function<void(hal::TimeNs)> listener) { sample_listener_ = std::move(listener); }

  // Faults.
  void power_on_reset(hal::TimeNs t);                  // brown-out: power-on defaults, asleep
  void stick_data_until(hal::TimeNs end) { stuck_until_ = end; }
  void force_fifo_overflow(hal::TimeNs t);
  // Another chip at this address: WHO_AM_I reads `value` until `end`.
  void answer_who_am_i_until(std::uint8_t value, hal::TimeNs end) {
    foreign_who_am_i_ = value;
    foreign_until_ = end;
  }
  // A single-event upset: the bits of `mask` in register `reg` flip; the chip acts on the new value.
  void flip_register_bits(std::uint8_t reg, std::uint8_t mask, hal::TimeNs t);

  // Inspection (tests, benchmarks).
  const RegisterBank& registers() const { return bank_; }
  const std::vector<RegisterError>& errors() const { return bank_.errors(); }
  std::string describe_errors() const;
  void clear_errors() { bank_.clear_errors(); }
  std::size_t fifo_bytes() const { return fifo_count_; }
  bool sampling() const { return running_; }
  double internal_rate_hz() const;  // gyro tick rate including the clock error
  double output_rate_hz() const;
  std::uint64_t output_samples() const { return output_samples_; }
  std::uint64_t fifo_overflows() const { return fifo_overflows_; }
  const Mpu6050Config& config() const { return config_; }
  // Ground truth for benchmarks: the source's true input (ImuSignalSource::true_input) through
  // this chip's own DLPF and decimation, unquantized, as of the sample now in the output registers;
  // empty when the source does not know it. The chip's reading minus C times this is its errors alone.
  const std::optional<ImuInput>& ideal_output() const { return ideal_output_; }

 private:
  std::uint8_t read_register(std::uint8_t reg, hal::TimeNs t);
  void write_register(std::uint8_t reg, std::uint8_t value, hal::TimeNs t);
  void write_pwr_mgmt_1(std::uint8_t value, hal::TimeNs t);
  void write_user_ctrl(hal::TimeNs t, std::uint8_t value);
  void signal_path_reset(std::uint8_t paths);
  void update_clocking(hal::TimeNs t);
  void configure_filters();

  void tick(hal::TimeNs t);
  void output_sample(hal::TimeNs t);
  std::size_t fifo_frame_bytes() const;
  std::size_t encode_frame(std::array<std::uint8_t, 14>& frame) const;
  void fifo_push(std::uint8_t byte);
  std::uint8_t fifo_pop();
  void fifo_clear();

  void raise_interrupt(std::uint8_t status_bits, hal::TimeNs t);
  void clear_interrupt_status(hal::TimeNs t);
  void drive_pin(hal::TimeNs t);

  ImuSignalSource& source_;
  Mpu6050Config config_;
  RegisterBank bank_;
  std::uint8_t pointer_ = 0;
  std::uint8_t foreign_who_am_i_ = 0;
  hal::TimeNs foreign_until_ = 0;

  // Sample clock.
  bool running_ = false;
  bool eight_khz_ = false;
  hal::TimeNs tick_origin_ = 0;
  std::int64_t tick_index_ = 0;
  double tick_period_ns_ = 1e6;
  hal::TimeNs next_tick_ = kNever;
  int ticks_since_output_ = 0;
  int accel_subsamples_ = 0;
  Eigen::Vector3d accel_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d ideal_accel_sum_ = Eigen::Vector3d::Zero();

  // Signal chain.
  mpu6050::Dlpf3 gyro_dlpf_;
  mpu6050::Dlpf3 accel_dlpf_;
  // The same chain on the true input alone (ideal_output()).
  mpu6050::Dlpf3 ideal_gyro_dlpf_;
  mpu6050::Dlpf3 ideal_accel_dlpf_;
  ImuInput ideal_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool have_ideal_ = false;
  std::optional<ImuInput> ideal_output_;
  Eigen::Vector3d gyro_radps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2_ = Eigen::Vector3d::Zero();
  double temp_c_ = mpu6050::kTempOffsetC;
  bool have_accel_ = false;
  hal::TimeNs stuck_until_ = 0;

  // FIFO.
  std::array<std::uint8_t, mpu6050::kFifoBytes> fifo_{};
  std::size_t fifo_head_ = 0;
  std::size_t fifo_count_ = 0;
  std::uint8_t fifo_last_read_ = 0;
  std::uint16_t fifo_count_latched_ = 0;

  // Interrupt pin.
  SimGpioLine* int_line_ = nullptr;
  bool int_asserted_ = false;
  hal::TimeNs pulse_end_ = kNever;

  std::function<void(hal::TimeNs)> sample_listener_;
  std::uint64_t output_samples_ = 0;
  std::uint64_t fifo_overflows_ = 0;
};

}  // namespace driftless::sim
