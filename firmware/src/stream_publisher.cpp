#include "driftless/firmware/stream_publisher.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/status_text.hpp"

namespace driftless::fw {
namespace {

constexpr std::uint64_t kHeartbeatIntervalUsec = 1'000'000;
// HIGHRES_IMU.fields_updated: x/y/z acc, x/y/z gyro, temperature.
constexpr std::uint16_t kHighresTemperatureUpdated = 0x1000;
constexpr std::uint16_t kHighresFieldsUpdated = 0x003F | kHighresTemperatureUpdated;

template <typename Scalar>
std::array<float, 3> to_float3(const est::Vec3T<Scalar>& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

// The stream carries the estimator's flags unchanged; the dialect documents the same bits.
static_assert(est::output_flags::sensor1_used == static_cast<unsigned>(mav::DriftlessOutputFlags::sensor1_used));
static_assert(est::output_flags::sensor2_used == static_cast<unsigned>(mav::DriftlessOutputFlags::sensor2_used));
static_assert(est::output_flags::filter_updated == static_cast<unsigned>(mav::DriftlessOutputFlags::filter_updated));
static_assert(est::output_flags::gyro_rejected == static_cast<unsigned>(mav::DriftlessOutputFlags::gyro_rejected));
static_assert(est::output_flags::accel_rejected == static_cast<unsigned>(mav::DriftlessOutputFlags::accel_rejected));
static_assert(est::output_flags::degraded == static_cast<unsigned>(mav::DriftlessOutputFlags::degraded));
static_assert(est::output_flags::timing_anomaly == static_cast<unsigned>(mav::DriftlessOutputFlags::timing_anomaly));
static_assert(est::output_flags::filter_recovered == static_cast<unsigned>(mav::DriftlessOutputFlags::filter_recovered));
static_assert(est::output_flags::servo_fault == static_cast<unsigned>(mav::DriftlessOutputFlags::servo_fault));
static_assert(est::output_flags::bias_step == static_cast<unsigned>(mav::DriftlessOutputFlags::bias_step));

// The mean of the sensors' fresh temperatures; without any, the field is not marked updated.
void set_temperature(mav::msg::HighresImu& m, const StreamSample& sample) {
  using F = mav::DriftlessSampleFlags;
  float sum = 0.0f;
  int count = 0;
  for (const auto& [index, fresh] : {std::pair{0, F::temp1_fresh}, std::pair{1, F::temp2_fresh}}) {
    if ((sample.sample_flags & static_cast<std::uint16_t>(fresh)) == 0) continue;
    sum += sample.temp_c[static_cast<std::size_t>(index)];
    ++count;
  }
  m.fields_updated = kHighresFieldsUpdated;
  if (count == 0) {
    m.fields_updated &= static_cast<std::uint16_t>(~kHighresTemperatureUpdated);
    return;
  }
  m.temperature = count == 2 ? 0.5f * sum : sum;
}

double per_second(double sample_rate_hz, int decimation) {
  return decimation > 0 ? sample_rate_hz / decimation : 0.0;
}

}  // namespace

StreamRates stream_rates_from(const UnitConfig& config) {
  StreamRates r;
  r.highres_decimation = config.link.highres_decimation;
  r.raw_decimation = config.link.raw_decimation;
  r.bias_decimation = bias_decimation(config);
  return r;
}

UnitStreams unit_streams(double sample_rate_hz, const StreamRates& rates, double status_rate_hz, bool is_signed) {
  return {{
      {&mav::msg::Heartbeat::info, 1.0, is_signed},
      {&mav::msg::HighresImu::info, per_second(sample_rate_hz, rates.highres_decimation), is_signed},
      {&mav::msg::DriftlessRawSample::info, per_second(sample_rate_hz, rates.raw_decimation), is_signed},
      {&mav::msg::DriftlessBias::info, per_second(sample_rate_hz, rates.bias_decimation), is_signed},
      {&mav::msg::DriftlessStatus::info, status_rate_hz, is_signed},
  }};
}

bool link_fits(double sample_rate_hz, const StreamRates& rates, double status_rate_hz, int baud, bool is_signed) {
  return mav::evaluate_link(unit_streams(sample_rate_hz, rates, status_rate_hz, is_signed), static_cast<std::uint32_t>(baud)).fits;
}

StreamPublisher::StreamPublisher(const UnitConfig& config, TxQueue* tx)
    : tx_(tx),
      encoder_(config.link.system_id, config.link.component_id),
      rates_(stream_rates_from(config)),
      status_interval_usec_(static_cast<std::uint64_t>(std::llround(1e6 / config.link.status_rate_hz))) {}

template <typename Message>
void StreamPublisher::queue(const Message& message) {
  std::array<std::uint8_t, mav::max_frame_length_v2> frame{};
  const std::size_t n = encoder_.encode(message, frame);
  if (n == 0) return;
  const std::span<const std::uint8_t> bytes(frame.data(), n);
  if (sink_ != nullptr) sink_->on_frame(bytes);
  if (tx_ != nullptr) tx_->push_frame(bytes);
}

void StreamPublisher::publish_sample(const StreamSample& sample, const UnitEstimatorOutput& out,
                                     const UnitEstimator& estimator) {
  ++samples_seen_;
  if (rates_.highres_decimation > 0 && samples_seen_ % static_cast<std::uint64_t>(rates_.highres_decimation) == 0) {
    mav::msg::HighresImu m;
    m.time_usec = sample.time_usec;
    m.xacc = static_cast<float>(out.accel_mps2.x());
    m.yacc = static_cast<float>(out.accel_mps2.y());
    m.zacc = static_cast<float>(out.accel_mps2.z());
    m.xgyro = static_cast<float>(out.gyro_radps.x());
    m.ygyro = static_cast<float>(out.gyro_radps.y());
    m.zgyro = static_cast<float>(out.gyro_radps.z());
    set_temperature(m, sample);
    m.id = 0;
    queue(m);
  }
  if (rates_.raw_decimation > 0 && samples_seen_ % static_cast<std::uint64_t>(rates_.raw_decimation) == 0) {
    mav::msg::DriftlessRawSample m;
    m.time_usec = sample.time_usec;
    m.sample_seq = sample.sample_seq;
    m.gyro1 = to_float3(sample.input.gyro_radps[0]);
    m.accel1 = to_float3(sample.input.accel_mps2[0]);
    m.gyro2 = to_float3(sample.input.gyro_radps[1]);
    m.accel2 = to_float3(sample.input.accel_mps2[1]);
    m.cmd_angle1 = static_cast<float>(sample.input.command_rad[0]);
    m.cmd_angle2 = static_cast<float>(sample.input.command_rad[1]);
    m.temp1 = sample.temp_c[0];
    m.temp2 = sample.temp_c[1];
    m.flags = sample.sample_flags;
    m.output_flags = out.flags;
    m.sensor2_offset = static_cast<std::int16_t>(std::clamp(std::lround(sample.input.sensor2_offset_s * 1e6), -32767L, 32767L));
    queue(m);
  }
  if (rates_.bias_decimation > 0 && samples_seen_ % static_cast<std::uint64_t>(rates_.bias_decimation) == 0) {
    const auto& g = estimator.gyro_filter();
    const auto& a = estimator.accel_filter();
    mav::msg::DriftlessBias m;
    m.time_usec = sample.time_usec;
    m.gyro_bias1 = to_float3(g.bias(0));
    m.gyro_bias2 = to_float3(g.bias(1));
    m.accel_bias1 = to_float3(a.bias(0));
    m.accel_bias2 = to_float3(a.bias(1));
    m.gyro_bias1_sigma = to_float3(g.sigma(0));
    m.gyro_bias2_sigma = to_float3(g.sigma(1));
    m.accel_bias1_sigma = to_float3(a.sigma(0));
    m.accel_bias2_sigma = to_float3(a.sigma(1));
    queue(m);
  }
}

HeartbeatIdentity heartbeat_identity(std::uint8_t component_id) {
  if (component_id == static_cast<std::uint8_t>(mav::MavComponent::autopilot1)) {
    return {static_cast<std::uint8_t>(mav::MavType::generic), static_cast<std::uint8_t>(mav::MavAutopilot::generic)};
  }
  return {static_cast<std::uint8_t>(mav::MavType::onboard_controller), static_cast<std::uint8_t>(mav::MavAutopilot::invalid)};
}

void StreamPublisher::publish_periodic(std::uint64_t now_usec, const UnitEstimator& estimator, const UnitHealth& health,
                                       const LoopCounters& counters, std::uint16_t last_output_flags) {
  if (now_usec >= next_heartbeat_usec_) {
    next_heartbeat_usec_ = now_usec + kHeartbeatIntervalUsec;
    mav::msg::Heartbeat m;
    const HeartbeatIdentity identity = heartbeat_identity(encoder_.component_id());
    m.type = identity.type;
    m.autopilot = identity.autopilot;
    m.base_mode = 0;
    m.custom_mode = health.rotation_enabled ? 1u : 0u;
    m.system_status = static_cast<std::uint8_t>(health.critical ? mav::MavState::critical : mav::MavState::active);
    queue(m);
  }
  if (now_usec >= next_status_usec_) {
    next_status_usec_ = now_usec + status_interval_usec_;
    mav::msg::DriftlessStatus m;
    m.time_usec = now_usec;
    m.schedule_state = health.schedule_state;
    m.output_flags = last_output_flags;
    m.gyro_updates = estimator.gyro_filter().accepted_updates();
    m.accel_updates = estimator.accel_filter().accepted_updates();
    m.gyro_rejected_updates = estimator.gyro_filter().rejected_updates();
    m.accel_rejected_updates = estimator.accel_filter().rejected_updates();
    m.loop_overruns = counters.overruns;
    m.timing_jitter_max = counters.jitter_max_us;
    m.i2c_errors = health.i2c_errors;
    m.fifo_overflows = health.fifo_overflows;
    m.sensor_resets = health.sensor_resets;
    m.pairing_drops = health.pairing_drops;
    m.servo_uncommanded_motions = health.servo_uncommanded_motions;
    m.servo_misplacements = health.servo_misplacements;
    m.servos_held_out = health.servos_held_out;
    m.signing = health.signing;
    m.rx_unauthenticated_commands = health.rx_unauthenticated_commands;
    m.starts = health.starts;
    m.unclean_starts = health.unclean_starts;
    m.calibration_page = health.calibration_page;
    m.servo_errors = counters.servo_errors;
    m.pwm_i2c_errors = health.pwm_i2c_errors;
    m.pwm_restarts = counters.pwm_restarts;
    m.data_ready_timeouts = counters.data_ready_timeouts;
    m.data_ready_spurious = counters.data_ready_spurious;
    m.clock_steps = counters.clock_steps;
    for (std::size_t i = 0; i < 2; ++i) m.samples_timed_by_read[i] = static_cast<std::uint32_t>(counters.samples_timed_by_read[i]);  // wraps, as every counter
    m.rx_bad_frames = health.rx_bad_frames;
    m.rx_unknown_messages = health.rx_unknown_messages;
    m.rotation_enabled = health.rotation_enabled ? 1 : 0;
    m.calibration_id = health.calibration_id;
    m.tx_frames_dropped = tx_ != nullptr ? static_cast<std::uint32_t>(tx_->frames_dropped()) : 0;
    queue(m);
  }
}

void StreamPublisher::publish_command_ack(std::uint16_t command, std::uint8_t result, std::uint8_t target_system,
                                          std::uint8_t target_component) {
  mav::msg::CommandAck m;
  m.command = command;
  m.result = result;
  m.target_system = target_system;
  m.target_component = target_component;
  queue(m);
}

void StreamPublisher::publish_text(mav::MavSeverity severity, std::string_view text) {
  if (++text_id_ == 0) text_id_ = 1;  // 0 means "a single chunk"
  mav::status_text_chunks(severity, text, text_id_, [&](const mav::msg::Statustext& m) { queue(m); });
}

}  // namespace driftless::fw
