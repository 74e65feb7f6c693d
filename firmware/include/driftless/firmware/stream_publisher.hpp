#pragma once
// Turns each estimator step into MAVLink frames on the transmit queue: HIGHRES_IMU with the
// combined corrected output, DRIFTLESS_RAW_SAMPLE with both sensors' inputs (enough to replay the
// estimator offline), DRIFTLESS_BIAS at its rate, DRIFTLESS_STATUS and HEARTBEAT at theirs.
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

#include "driftless/estimator/estimator.hpp"
#include "driftless/firmware/estimator_scalar.hpp"
#include "driftless/firmware/loop_counters.hpp"
#include "driftless/firmware/tx_queue.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/encoder.hpp"
#include "driftless/mavlink/link_budget.hpp"

namespace driftless::fw {

// One dual sample as it enters the estimator: float-rounded exactly as the raw message carries
// it, so replaying the stream feeds the estimator the very same numbers.
struct StreamSample {
  std::uint64_t time_usec = 0;
  std::uint32_t sample_seq = 0;
  est::DualImuSample input;
  // As DRIFTLESS_RAW_SAMPLE carries them; NaN where the sensor gave no temperature.
  std::array<float, 2> temp_c{std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN()};
  std::uint16_t sample_flags = 0;
};

struct UnitHealth {
  std::uint8_t schedule_state = 0;
  bool rotation_enabled = true;
  std::array<std::uint32_t, 2> i2c_errors{};
  std::array<std::uint32_t, 2> fifo_overflows{};
  std::array<std::uint32_t, 2> sensor_resets{};
  std::uint32_t pairing_drops = 0;
  std::uint32_t rx_bad_frames = 0;
  std::uint32_t rx_unknown_messages = 0;
  std::uint32_t calibration_id = 0;
  std::array<std::uint32_t, 2> servo_uncommanded_motions{};
  std::array<std::uint32_t, 2> servo_misplacements{};
  std::uint8_t servos_held_out = 0;  // bit i: the servo watch holds sensor i + 1 out
  std::uint8_t signing = 0;           // DRIFTLESS_STATUS.signing
  std::uint32_t rx_unauthenticated_commands = 0;
  std::uint32_t starts = 0;          // DRIFTLESS_STATUS.starts (0: no state kept)
  std::uint32_t unclean_starts = 0;
  std::uint8_t calibration_page = 0;  // CalibrationPageState: a board's flash page, 0 elsewhere
  std::uint32_t pwm_i2c_errors = 0;  // the PCA9685's driver counters
  // A sensor is not running, its data froze, or the servo watch holds it out: HEARTBEAT says
  // MAV_STATE_CRITICAL.
  bool critical = false;
};

struct StreamRates {
  int highres_decimation = 1;  // 0: off
  int raw_decimation = 1;      // 0: off
  int bias_decimation = 20;    // 0: off
};

StreamRates stream_rates_from(const UnitConfig& config);

// The unit's five streams at these rates, as the link budget counts them.
using UnitStreams = std::array<mav::Stream, 5>;
UnitStreams unit_streams(double sample_rate_hz, const StreamRates& rates, double status_rate_hz, bool is_signed = false);
// Whether the streams fit the baud rate at their worst case. Heap-free: the loop asks it for every
// rate command from the laptop.
bool link_fits(double sample_rate_hz, const StreamRates& rates, double status_rate_hz, int baud, bool is_signed = false);

// Sees every frame as it is encoded, whether or not the link takes it (a recorder).
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void on_frame(std::span<const std::uint8_t> frame) = 0;
};

// What the HEARTBEAT says the unit is. Component 1 (MAV_COMP_ID_AUTOPILOT1, the default) presents the
// unit as a vehicle of its own: type GENERIC, autopilot GENERIC, which is what QGroundControl needs
// to list it (it drops heartbeats of other components and of type ONBOARD_CONTROLLER, GCS, GIMBAL,
// ADSB). Any other component id is a component beside the system's autopilot: type
// ONBOARD_CONTROLLER, autopilot INVALID, as MAVLink asks of a component that is not the flight
// controller, so a ground station does not take it for a second vehicle (docs/mavlink/protocol.md).
struct HeartbeatIdentity {
  std::uint8_t type = 0;
  std::uint8_t autopilot = 0;
};
HeartbeatIdentity heartbeat_identity(std::uint8_t component_id);

class StreamPublisher {
 public:
  // `tx` null: nothing is queued for a link (frames still reach the sink).
  StreamPublisher(const UnitConfig& config, TxQueue* tx);
  void set_sink(FrameSink* sink) { sink_ = sink; }

  // After each estimator step: HIGHRES_IMU, RAW_SAMPLE and (every bias_decimation samples) BIAS,
  // all stamped with the sample's time, so a replay can match them sample for sample.
  void publish_sample(const StreamSample& sample, const UnitEstimatorOutput& out, const UnitEstimator& estimator);
  // Called once per loop iteration; sends HEARTBEAT (1 Hz) and STATUS when due.
  void publish_periodic(std::uint64_t now_usec, const UnitEstimator& estimator, const UnitHealth& health,
                        const LoopCounters& counters, std::uint16_t last_output_flags);
  void publish_command_ack(std::uint16_t command, std::uint8_t result, std::uint8_t target_system,
                           std::uint8_t target_component);
  // A STATUSTEXT, in chunks when it is longer than one frame holds (mavlink/status_text.hpp).
  void publish_text(mav::MavSeverity severity, std::string_view text);

  void set_rates(const StreamRates& rates) { rates_ = rates; }
  const StreamRates& rates() const { return rates_; }
  std::uint64_t frames_encoded() const { return encoder_.frames_encoded(); }
  mav::Encoder& encoder() { return encoder_; }
  const mav::Encoder& encoder_const() const { return encoder_; }
  void enable_signing(const mav::SigningKey& key, std::uint8_t link_id, std::uint64_t timestamp) {
    encoder_.enable_signing(key, link_id, timestamp);
  }
  void set_signing_time(std::uint64_t timestamp) { encoder_.set_signing_time(timestamp); }
  bool signing() const { return encoder_.signing(); }

 private:
  template <typename Message>
  void queue(const Message& message);

  TxQueue* tx_;
  FrameSink* sink_ = nullptr;
  mav::Encoder encoder_;
  StreamRates rates_;
  std::uint64_t status_interval_usec_;
  std::uint64_t next_heartbeat_usec_ = 0;
  std::uint64_t next_status_usec_ = 0;
  std::uint64_t samples_seen_ = 0;
  std::uint16_t text_id_ = 0;  // the last STATUSTEXT id used
};

}  // namespace driftless::fw
