#pragma once
// The bare-metal-style superloop that runs the unit, written only against hal/ interfaces:
//   wait for data ready → read both sensors → pair and time-stamp → advance the schedule and
//   command the servos → estimator step → encode and queue frames → health → commands.
// No threads; nothing allocates after construction.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "driftless/drivers/mpu6050.hpp"
#include "driftless/drivers/pca9685.hpp"
#include "driftless/drivers/servo.hpp"
#include "driftless/estimator/estimator.hpp"
#include "driftless/firmware/board.hpp"
#include "driftless/firmware/calibration_page.hpp"
#include "driftless/firmware/command_handler.hpp"
#include "driftless/firmware/data_ready_edges.hpp"
#include "driftless/firmware/loop_counters.hpp"
#include "driftless/firmware/sample_clock.hpp"
#include "driftless/firmware/sample_pairer.hpp"
#include "driftless/firmware/stream_publisher.hpp"
#include "driftless/firmware/tx_queue.hpp"
#include "driftless/firmware/unit_config.hpp"

namespace driftless::fw {

class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  virtual void on_sample(const StreamSample& sample, const UnitEstimatorOutput& out) = 0;
};

class Superloop final : public CommandTarget {
 public:
  Superloop(const Board& board, const UnitConfig& config);

  // Brings up both IMUs, the PWM chip and the servos. On failure `error` says what to check.
  bool start(std::string& error);
  // After a start that failed: HEARTBEAT (critical) and DRIFTLESS_STATUS when due, and `error` as a
  // STATUSTEXT, handed to the link. A board that retries its start calls it after each attempt, so
  // that a laptop sees why the unit does not stream (a program that ends calls it once).
  void report_not_started(std::string_view error);
  // One pass of the loop; returns after at most a few sample periods.
  void iterate();
  // At shutdown: hands the link what is still queued. False if some could not be sent.
  bool drain_link();

  void set_observer(SampleObserver* observer) { observer_ = observer; }
  void set_frame_sink(FrameSink* sink) { publisher_.set_sink(sink); }
  // What the program's state folder remembers, for DRIFTLESS_STATUS (a restart made visible).
  void set_start_record(std::uint32_t starts, std::uint32_t unclean_starts) {
    starts_ = starts;
    unclean_starts_ = unclean_starts;
  }
  // What became of the board's calibration page (a board image's start), for DRIFTLESS_STATUS.
  void set_calibration_page(CalibrationPageState state) { calibration_page_ = state; }
  // No signing timestamp at or below `timestamp` is used or accepted from now on (the one saved
  // before a restart, so that commands captured before it cannot be replayed).
  void set_signing_floor(std::uint64_t timestamp) {
    publisher_.set_signing_time(timestamp);
    commands_.advance_signing_time(timestamp);
  }
  // The newest signing timestamp used or accepted so far (to be saved).
  std::uint64_t signing_time_in_use() const {
    return std::max(publisher_.encoder_const().last_signing_timestamp(), commands_.signing_time());
  }

  // CommandTarget
  void set_rotation_enabled(bool enabled) override { rotation_enabled_ = enabled; }
  void reset_filter() override { estimator_.reset(); }
  bool set_stream_rates(const StreamRates& rates) override;
  StreamRates stream_rates() const override { return publisher_.rates(); }

  const UnitEstimator& estimator() const { return estimator_; }
  const LoopCounters& counters() const { return counters_; }
  const drv::Mpu6050& imu(int sensor) const { return *imu_[static_cast<std::size_t>(sensor)]; }
  const SamplePairer& pairer() const { return pairer_; }
  const DataReadyEdges& data_ready_edges(int sensor) const { return edges_[static_cast<std::size_t>(sensor)]; }
  const TxQueue& tx() const { return tx_; }
  const StreamPublisher& publisher() const { return publisher_; }
  const CommandHandler& commands() const { return commands_; }
  hal::TimeNs boot_time() const { return boot_ns_; }
  // What DRIFTLESS_STATUS and HEARTBEAT report now.
  UnitHealth health() const;
  bool rotation_enabled() const { return rotation_enabled_; }

 private:
  void wait_for_data();
  void read_sensors();
  // Both samples, or one of them null when that sensor is not delivering.
  void process(const drv::ImuSample* first, const drv::ImuSample* second);
  void command_servos(const std::array<double, 2>& command);
  // The MAVLink signing timestamp now, from the board's wall clock origin and its clock.
  std::uint64_t signing_time() const;
  // HEARTBEAT and DRIFTLESS_STATUS when due, on the signing clock when the link is signed.
  void publish_periodic(std::uint16_t output_flags);
  std::uint64_t since_boot_usec(hal::TimeNs t) const;
  // Running and its data moving: only then does its sample wait for a partner.
  bool delivering(std::size_t sensor) const;
  void track_jitter(hal::TimeNs edge);
  // Whether a data-ready edge lies on the sample grid of the last edge a sample raised.
  bool on_sample_grid(hal::TimeNs edge) const;
  // The PCA9685 checked once a second and after a failed command; set up again when it lost its
  // configuration (a brown-out), and the servos' pulses driven again.
  void watch_pwm_chip();
  void rebase_after_clock_step(hal::TimeNs step);
  // Sensor 2's edges queued since the last read (sensor 1's come through wait_for_data).
  void collect_data_ready_edges(std::size_t sensor);
  // The sample's instant on its sensor's sample clock: from its data-ready edge where the edges
  // say it, else from the read's bounds.
  hal::TimeNs sample_instant(std::size_t sensor, const drv::ImuSample& sample);

  Board board_;
  UnitConfig config_;
  hal::TimeNs period_ns_;
  std::array<std::unique_ptr<drv::Mpu6050>, 2> imu_;
  std::optional<drv::Pca9685> pca_;
  std::array<std::unique_ptr<drv::Pca9685PwmOutput>, 2> pca_channel_;
  std::array<std::unique_ptr<drv::Servo>, 2> servo_;
  UnitEstimator estimator_;
  std::array<SampleClock, 2> sample_clock_;
  std::array<DataReadyEdges, 2> edges_;
  SamplePairer pairer_;
  TxQueue tx_;
  StreamPublisher publisher_;
  CommandHandler commands_;
  LoopCounters counters_;
  SampleObserver* observer_ = nullptr;

  std::array<drv::ImuSample, 64> read_buffer_{};
  std::array<drv::Mpu6050State, 2> last_state_{drv::Mpu6050State::running, drv::Mpu6050State::running};
  hal::TimeNs boot_ns_ = 0;
  hal::TimeNs next_poll_ns_ = 0;
  hal::TimeNs expected_edge_ns_ = 0;
  hal::TimeNs last_grid_edge_ns_ = 0;
  // Since when sensor 2's line has been silent while its sensor ran (0: not yet read).
  hal::TimeNs sensor2_line_silent_since_ns_ = 0;
  hal::TimeNs next_pwm_check_ns_ = 0;
  std::uint32_t servo_errors_checked_ = 0;
  hal::TimeNs jitter_window_end_ns_ = 0;
  std::uint32_t jitter_window_max_us_ = 0;
  bool rotation_enabled_ = true;
  std::uint32_t starts_ = 0;
  std::uint32_t unclean_starts_ = 0;
  CalibrationPageState calibration_page_ = CalibrationPageState::not_used;
  double schedule_time_s_ = 0.0;
  double last_sample_t_s_ = 0.0;
  bool have_sample_ = false;
  std::array<double, 2> scheduled_{0.0, 0.0};  // what the schedule asked for
  std::array<double, 2> commanded_{0.0, 0.0};  // what the servo's real pulse commands: used to de-rotate
  bool servos_commanded_ = false;
  bool pairing_lost_ = false;
  std::uint32_t sample_seq_ = 0;
  std::uint16_t last_output_flags_ = 0;
  std::uint8_t schedule_state_ = 0;
};

}  // namespace driftless::fw
