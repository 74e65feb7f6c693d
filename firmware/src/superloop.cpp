#include "driftless/firmware/superloop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "driftless/firmware/as_transmitted.hpp"
#include "driftless/firmware/device_settings.hpp"
#include "driftless/mavlink/dialect.hpp"

namespace driftless::fw {
namespace {

constexpr hal::TimeNs kBringUpTimeout = 2'000'000'000;

// DRIFTLESS_RAW_SAMPLE.flags, named as the dialect names them.
namespace sample_flags {
using F = mav::DriftlessSampleFlags;
constexpr auto bit(F f) { return static_cast<std::uint16_t>(f); }
constexpr std::uint16_t gyro1_fresh = bit(F::gyro1_fresh), accel1_fresh = bit(F::accel1_fresh), temp1_fresh = bit(F::temp1_fresh);
constexpr std::uint16_t gyro2_fresh = bit(F::gyro2_fresh), accel2_fresh = bit(F::accel2_fresh), temp2_fresh = bit(F::temp2_fresh);
constexpr std::uint16_t sensor1_saturated = bit(F::sensor1_saturated), sensor2_saturated = bit(F::sensor2_saturated);
constexpr std::uint16_t servos_settled = bit(F::servos_settled);
}  // namespace sample_flags

bool saturated(const std::array<double, 3>& v, double full_scale) {
  for (double x : v) {
    if (std::abs(x) >= 0.999 * full_scale) return true;
  }
  return false;
}

// The start-up error text. printf-style rather than fmt, which a microcontroller build lacks.
[[gnu::format(printf, 1, 2)]] std::string describe(const char* format, ...) {
  std::array<char, 512> text{};
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(text.data(), text.size(), format, args);
  va_end(args);
  return std::string(text.data(), static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(text.size()) - 1)));
}

int width(std::string_view text) { return static_cast<int>(text.size()); }

}  // namespace

Superloop::Superloop(const Board& board, const UnitConfig& config)
    : board_(board),
      config_(config),
      period_ns_(sample_period_ns(config)),
      estimator_(config.estimator),
      sample_clock_{SampleClock(period_ns_), SampleClock(period_ns_)},
      edges_{DataReadyEdges(period_ns_), DataReadyEdges(period_ns_)},
      pairer_(period_ns_, config.estimator.align_sample_instants),
      publisher_(config, board.link != nullptr ? &tx_ : nullptr),
      commands_(config.link.system_id, config.link.component_id) {
  for (int i = 0; i < 2; ++i) {
    imu_[static_cast<std::size_t>(i)] = std::make_unique<drv::Mpu6050>(*board_.i2c, *board_.clock, mpu6050_settings(config_, i));
    sample_clock_[static_cast<std::size_t>(i)].detect_forward_steps(config_.imu.read_mode == ImuReadMode::fifo);
  }
  const std::uint64_t now = signing_time();
  if (config_.link.signing_key) {
    publisher_.enable_signing(*config_.link.signing_key, config_.link.signing_link_id, now);
    commands_.require_signatures(*config_.link.signing_key, now);
  }
  commands_.set_accept_unsigned(config_.link.accept_unsigned_commands.value_or(!config_.link.signing_key.has_value()));
}

std::uint64_t Superloop::signing_time() const {
  const hal::TimeNs now = board_.clock->now();
  return mav::signing_timestamp_from_unix_usec(board_.unix_usec_at_clock_zero +
                                               static_cast<std::uint64_t>(std::max<hal::TimeNs>(0, now) / 1000));
}

bool Superloop::start(std::string& error) {
  boot_ns_ = board_.clock->now();
  for (int i = 0; i < 2; ++i) {
    auto& imu = *imu_[static_cast<std::size_t>(i)];
    if (!imu.bring_up(kBringUpTimeout)) {
      const std::string_view why = drv::to_string(imu.last_fault());
      error = describe(
          "sensor %d (MPU6050 at I2C address 0x%02x) did not start: %.*s (WHO_AM_I read 0x%02x, expected 0x68). "
          "Check its wiring and power, that AD0 is %s for this address, and imu.address%d in the configuration.",
          i + 1, unsigned{imu.config().address}, width(why), why.data(), unsigned{imu.last_who_am_i()},
          imu.config().address == 0x69 ? "high" : "low", i + 1);
      return false;
    }
  }
  std::array<hal::PwmOutput*, 2> outputs = board_.servo_pwm;
  if (outputs[0] == nullptr || outputs[1] == nullptr) {
    pca_.emplace(*board_.i2c, *board_.clock, pca9685_settings(config_));
    if (const drv::Pca9685Status s = pca_->init(); s != drv::Pca9685Status::ok) {
      const std::string_view why = drv::to_string(s);
      error = describe("the servo PWM chip (PCA9685 at I2C address 0x%02x) did not start: %.*s. "
                       "Check its wiring and servo.pca9685_address.",
                       unsigned{config_.servo.pca9685_address}, width(why), why.data());
      return false;
    }
    for (std::size_t i = 0; i < 2; ++i) {
      if (outputs[i] != nullptr) continue;
      pca_channel_[i] = std::make_unique<drv::Pca9685PwmOutput>(*pca_, static_cast<std::uint8_t>(config_.servo.channel[i]));
      outputs[i] = pca_channel_[i].get();
    }
  }
  const est::ScheduleState initial = est::schedule_at(config_.estimator.schedule, 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    servo_[i] = std::make_unique<drv::Servo>(*outputs[i], servo_settings(config_, static_cast<int>(i)));
    const drv::ServoResult r = servo_[i]->set_angle(initial.command_rad[i]);
    const drv::ServoStatus e = servo_[i]->enable();
    if (!drv::command_applied(r.status) || e != drv::ServoStatus::ok) {
      const std::string_view why = drv::to_string(!drv::command_applied(r.status) ? r.status : e);
      // %d, not %zu: newlib's printf is built without the C99 length modifiers.
      const int servo = static_cast<int>(i) + 1;
      error = describe("servo %d could not be commanded: %.*s. Check servo.pulse_at_*_end_us%d.", servo, width(why), why.data(),
                       servo);
      return false;
    }
    scheduled_[i] = initial.command_rad[i];
    commanded_[i] = r.applied_angle_rad;
  }
  servos_commanded_ = true;
  next_poll_ns_ = board_.clock->now() + period_ns_;
  jitter_window_end_ns_ = board_.clock->now() + hal::kNsPerSecond;
  return true;
}

void Superloop::report_not_started(std::string_view error) {
  publish_periodic(0);
  publisher_.publish_text(mav::MavSeverity::critical, error);
  if (board_.link != nullptr) tx_.flush(*board_.link);
}

void Superloop::publish_periodic(std::uint16_t output_flags) {
  const hal::TimeNs now = board_.clock->now();
  if (publisher_.signing() || commands_.checks_signatures()) {
    const std::uint64_t signing_now = signing_time();
    publisher_.set_signing_time(signing_now);
    commands_.advance_signing_time(signing_now);
  }
  publisher_.publish_periodic(since_boot_usec(now), estimator_, health(), counters_, output_flags);
}

std::uint64_t Superloop::since_boot_usec(hal::TimeNs t) const {
  return static_cast<std::uint64_t>(std::max<hal::TimeNs>(0, t - boot_ns_) / 1000);
}

void Superloop::iterate() {
  ++counters_.iterations;
  wait_for_data();
  const hal::TimeNs woke = board_.clock->now();
  read_sensors();
  watch_pwm_chip();
  SamplePair pair;
  while (pairer_.pop(pair)) process(&pair.sensor[0], &pair.sensor[1]);
  // Pairing that has failed must not stop the stream silently: it is flagged (HEARTBEAT critical,
  // sensor 2 stale), sensor 1 carries on alone, and both sample clocks start again from their
  // bounds so the pairs can come back.
  if (pairer_.pairing_lost() && !pairing_lost_) {
    ++counters_.pairing_losses;
    for (SampleClock& c : sample_clock_) c.reset();
    pairer_.clear(1);  // stamped by the clock that went wrong
  }
  pairing_lost_ = pairer_.pairing_lost();
  // A sensor that stopped answering or froze must not stop the unit: the other carries on alone.
  for (int i = 0; i < 2; ++i) {
    const bool partner_missing = !delivering(static_cast<std::size_t>(1 - i)) || (pairing_lost_ && i == 0);
    if (!partner_missing) continue;
    drv::ImuSample single;
    while (pairer_.pop_single(i, single)) process(i == 0 ? &single : nullptr, i == 1 ? &single : nullptr);
  }

  publish_periodic(last_output_flags_);
  if (board_.link != nullptr) {
    tx_.flush(*board_.link);
    commands_.poll(*board_.link, *this, publisher_);
    // The spec: a newer timestamp accepted from the laptop becomes the unit's own.
    publisher_.set_signing_time(commands_.signing_time());
  }
  if (board_.clock->now() - woke > period_ns_) ++counters_.overruns;
}

bool Superloop::drain_link() {
  if (board_.link == nullptr) return true;
  for (int attempt = 0; attempt < 100 && tx_.queued_bytes() > 0; ++attempt) {
    if (!tx_.flush(*board_.link)) return false;
  }
  return tx_.queued_bytes() == 0;
}

void Superloop::wait_for_data() {
  hal::MonotonicClock& clock = *board_.clock;
  if (hal::EdgeInput* line = board_.data_ready[0]) {
    hal::EdgeEvent event{};
    switch (line->wait_edge(3 * period_ns_, event)) {
      case hal::EdgeWait::edge:
        if (on_sample_grid(event.timestamp)) {
          track_jitter(event.timestamp);
          edges_[0].add(event.timestamp);
        } else {
          ++counters_.data_ready_spurious;
          return;  // reading on it is harmless, but it is no sample's edge: no wait, no jitter
        }
        break;
      case hal::EdgeWait::timeout: ++counters_.data_ready_timeouts; break;
      case hal::EdgeWait::error:
        ++counters_.data_ready_errors;
        clock.sleep_until(clock.now() + period_ns_);  // never spin on a broken line
        break;
    }
    return;
  }
  clock.sleep_until(next_poll_ns_);
  next_poll_ns_ += period_ns_;
  if (next_poll_ns_ < clock.now()) next_poll_ns_ = clock.now() + period_ns_;  // fell far behind: resync
}

// A sample's edge comes a whole number of periods after the last one (missed edges leave
// whole periods out); the chips' clocks are within 0.1 %, far inside the quarter period allowed.
bool Superloop::on_sample_grid(hal::TimeNs edge) const {
  if (last_grid_edge_ns_ == 0 || edge < last_grid_edge_ns_) return true;
  const hal::TimeNs since = edge - last_grid_edge_ns_;
  // Far from the last one the grid is no longer known to a quarter period: accept, start again.
  if (since > 20 * period_ns_) return true;
  const hal::TimeNs phase = since % period_ns_;
  return since >= period_ns_ / 2 && std::min(phase, period_ns_ - phase) <= period_ns_ / 4;
}

void Superloop::watch_pwm_chip() {
  if (!pca_) return;
  const hal::TimeNs now = board_.clock->now();
  if (now < next_pwm_check_ns_ && counters_.servo_errors == servo_errors_checked_) return;
  next_pwm_check_ns_ = now + hal::kNsPerSecond;
  servo_errors_checked_ = counters_.servo_errors;
  if (pca_->check() != drv::Pca9685Status::readback_mismatch) return;  // fine, or not answering yet
  if (pca_->init() != drv::Pca9685Status::ok) return;
  ++counters_.pwm_restarts;
  for (std::size_t i = 0; i < 2; ++i) {
    if (servo_[i]->enabled() && servo_[i]->enable() != drv::ServoStatus::ok) ++counters_.servo_errors;
  }
  servo_errors_checked_ = counters_.servo_errors;
}

void Superloop::track_jitter(hal::TimeNs edge) {
  last_grid_edge_ns_ = edge;
  if (expected_edge_ns_ != 0) {
    const auto deviation_us = static_cast<std::uint32_t>(std::llabs(edge - expected_edge_ns_) / 1000);
    jitter_window_max_us_ = std::max(jitter_window_max_us_, deviation_us);
  }
  expected_edge_ns_ = edge + period_ns_;
  if (edge >= jitter_window_end_ns_) {
    counters_.jitter_max_us = jitter_window_max_us_;
    jitter_window_max_us_ = 0;
    jitter_window_end_ns_ = edge + hal::kNsPerSecond;
  }
}

void Superloop::collect_data_ready_edges(std::size_t sensor) {
  hal::EdgeInput* line = board_.data_ready[sensor];
  if (line == nullptr || sensor == 0) return;
  hal::EdgeEvent event{};
  const std::uint64_t refused_before = edges_[sensor].off_grid();
  std::size_t edges = 0;
  // The kernel keeps 16 events: more than a few periods' worth is never waiting.
  while (edges < DataReadyEdges::kCapacity && line->wait_edge(0, event) == hal::EdgeWait::edge) {
    edges_[sensor].add(event.timestamp);
    ++edges;
  }
  // Sensor 2's edges off its sample grid are spurious as sensor 1's are (its others are judged in wait_for_data).
  counters_.data_ready_spurious += static_cast<std::uint32_t>(edges_[sensor].off_grid() - refused_before);
  // A dead line leaves the samples timed by the reads (a couple of per cent of a healthy line's
  // are too, so that count cannot tell): silence while the chip runs is counted as sensor 1's is,
  // one timeout per three periods.
  const hal::TimeNs now = board_.clock->now();
  if (edges > 0 || imu_[sensor]->state() != drv::Mpu6050State::running || sensor2_line_silent_since_ns_ == 0) {
    sensor2_line_silent_since_ns_ = now;
  } else if (now - sensor2_line_silent_since_ns_ >= 3 * period_ns_) {
    ++counters_.data_ready_timeouts;
    sensor2_line_silent_since_ns_ = now;
  }
}

hal::TimeNs Superloop::sample_instant(std::size_t sensor, const drv::ImuSample& sample) {
  if (const std::optional<hal::TimeNs> edge = edges_[sensor].sample_instant(sample.read_at, sample.latched_by, sample.newer_records)) {
    return sample_clock_[sensor].stamp(*edge, *edge);
  }
  ++counters_.samples_timed_by_read[sensor];
  return sample_clock_[sensor].stamp(sample.timestamp, sample.not_before);
}

void Superloop::read_sensors() {
  for (std::size_t i = 0; i < 2; ++i) {
    drv::Mpu6050& imu = *imu_[i];
    const drv::Mpu6050::PollResult r = imu.poll(read_buffer_);
    collect_data_ready_edges(i);
    // A flushed or overflowed FIFO lost samples: the even spacing no longer runs through the gap.
    if (r.fault == drv::Mpu6050Fault::fifo_overflow || r.fault == drv::Mpu6050Fault::fifo_misaligned) sample_clock_[i].reset();
    for (std::size_t k = 0; k < r.samples; ++k) {
      drv::ImuSample sample = read_buffer_[k];
      // Stamped even when withheld: the chip did take a sample in that period, so the even
      // spacing runs on through a freeze instead of falling a period behind per repeat.
      sample.timestamp = sample_instant(i, sample);
      if (const hal::TimeNs step = sample_clock_[i].clock_step(); step != 0) rebase_after_clock_step(step);
      // A frozen chip's repeat is no measurement: it must not reach the estimator as fresh.
      if (sample.repeats_previous) {
        ++counters_.repeated_samples_withheld;
        continue;
      }
      pairer_.push(static_cast<int>(i), sample);
    }
    const drv::Mpu6050State state = imu.state();
    if (last_state_[i] == drv::Mpu6050State::running && state != drv::Mpu6050State::running) {
      ++counters_.sensor_restarts;
      pairer_.clear(static_cast<int>(i));  // its FIFO history is gone; stale samples must not pair
      sample_clock_[i].reset();
    }
    last_state_[i] = state;
  }
}

// The board's clock stepped by `step` while the chips sampled on: the stream's time (since boot)
// must neither run back nor leap, so boot moves with the clock. Both sensors' queued samples are
// stamped on the old base and cannot pair with new ones: both start again from their bounds.
void Superloop::rebase_after_clock_step(hal::TimeNs step) {
  boot_ns_ += step;
  next_poll_ns_ += step;
  jitter_window_end_ns_ += step;
  expected_edge_ns_ = 0;
  last_grid_edge_ns_ = 0;
  ++counters_.clock_steps;
  pairer_.clear(0);
  pairer_.clear(1);
  for (SampleClock& c : sample_clock_) c.reset();
  for (DataReadyEdges& e : edges_) e.clear();
}

// A command the servo did not take is tried again on the next sample, not at the next change of
// the schedule; until it is taken the firmware keeps de-rotating with the angle the servo holds.
void Superloop::command_servos(const std::array<double, 2>& command) {
  for (std::size_t i = 0; i < 2; ++i) {
    if (command[i] == scheduled_[i]) continue;
    const drv::ServoResult r = servo_[i]->set_angle(command[i]);
    if (!drv::command_applied(r.status) ||
        (config_.servo.cut_pulse_at_rest && servo_[i]->enable() != drv::ServoStatus::ok)) {
      ++counters_.servo_errors;
      continue;
    }
    scheduled_[i] = command[i];
    commanded_[i] = r.applied_angle_rad;
  }
}

void Superloop::process(const drv::ImuSample* first, const drv::ImuSample* second) {
  const std::array<const drv::ImuSample*, 2> sensor{first, second};
  const hal::TimeNs t_ns = first != nullptr ? first->timestamp : second->timestamp;
  StreamSample s;
  s.time_usec = since_boot_usec(t_ns);
  // Division by 1e6 is correctly rounded, so a recording's "t_s" text parses back to this double.
  const double t_s = static_cast<double>(s.time_usec) / 1e6;
  if (have_sample_ && rotation_enabled_) schedule_time_s_ += t_s - last_sample_t_s_;
  last_sample_t_s_ = t_s;
  have_sample_ = true;

  const est::ScheduleState st = est::schedule_at(config_.estimator.schedule, schedule_time_s_);
  schedule_state_ = static_cast<std::uint8_t>(st.state);
  if (rotation_enabled_) command_servos(st.command_rad);
  if (config_.servo.cut_pulse_at_rest) {
    for (std::size_t i = 0; i < 2; ++i) {
      if (st.settled[i] && servo_[i]->enabled() && servo_[i]->disable() != drv::ServoStatus::ok) ++counters_.servo_errors;
    }
  }

  s.sample_seq = sample_seq_++;
  s.input.t_s = t_s;
  if (first != nullptr && second != nullptr) {
    // In whole µs, as DRIFTLESS_RAW_SAMPLE carries it, so that a replay sees the same input.
    const hal::TimeNs offset_us = std::clamp<hal::TimeNs>((second->timestamp - first->timestamp) / 1000, -32767, 32767);
    s.input.sensor2_offset_s = static_cast<double>(offset_us) / 1e6;
  }
  std::uint16_t flags = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    s.input.command_rad[i] = as_transmitted(commanded_[i]);
    if (sensor[i] == nullptr) continue;  // its fields stay zero and are flagged stale
    const drv::ImuSample& m = *sensor[i];
    s.input.gyro_radps[i] = as_transmitted(m.gyro_radps);
    s.input.accel_mps2[i] = as_transmitted(m.accel_mps2);
    flags |= i == 0 ? sample_flags::gyro1_fresh | sample_flags::accel1_fresh : sample_flags::gyro2_fresh | sample_flags::accel2_fresh;
    if (m.temp_valid) {  // otherwise NaN: the filters keep their last temperature offset
      s.temp_c[i] = static_cast<float>(m.temp_c);
      s.input.temp_c[i] = as_transmitted(m.temp_c);
      flags |= i == 0 ? sample_flags::temp1_fresh : sample_flags::temp2_fresh;
    }
    const drv::Mpu6050Scales& sc = imu_[i]->scales();
    if (saturated(m.gyro_radps, sc.gyro_radps_per_lsb * 32767.0) || saturated(m.accel_mps2, sc.accel_mps2_per_lsb * 32767.0))
      flags |= i == 0 ? sample_flags::sensor1_saturated : sample_flags::sensor2_saturated;
  }
  const UnitEstimator::Sample input = est::cast_sample<EstimatorScalar>(s.input);
  const UnitEstimatorOutput& out = (first != nullptr && second != nullptr) ? estimator_.step(input)
                                   : estimator_.step_single(first != nullptr ? 0 : 1, input);
  if (out.settled[0] && out.settled[1]) flags |= sample_flags::servos_settled;
  s.sample_flags = flags;
  last_output_flags_ = out.flags;
  ++counters_.pairs;
  publisher_.publish_sample(s, out, estimator_);
  if (observer_ != nullptr) observer_->on_sample(s, out);
}

bool Superloop::delivering(std::size_t sensor) const {
  const drv::Mpu6050& imu = *imu_[sensor];
  return imu.state() == drv::Mpu6050State::running && !imu.data_frozen();
}

UnitHealth Superloop::health() const {
  UnitHealth h;
  h.schedule_state = schedule_state_;
  h.rotation_enabled = rotation_enabled_;
  for (std::size_t i = 0; i < 2; ++i) {
    const drv::Mpu6050Counters& c = imu_[i]->counters();
    h.i2c_errors[i] = c.bus_nacks + c.bus_errors;
    h.fifo_overflows[i] = c.fifo_overflows;
    h.sensor_resets[i] = c.resets > 0 ? c.resets - 1 : 0;  // the first reset is the bring-up
    if (!delivering(i)) h.critical = true;
  }
  if (pairing_lost_) h.critical = true;
  h.pairing_drops = pairer_.unpaired_drops() + pairer_.overflow_drops();
  const mav::ParserStats& rx = commands_.parser_stats();
  h.rx_bad_frames = static_cast<std::uint32_t>(rx.crc_errors + rx.length_errors + rx.incompatible_frames);
  h.rx_unknown_messages = static_cast<std::uint32_t>(rx.unknown_messages);
  h.rx_unauthenticated_commands = commands_.unauthenticated_total();
  h.starts = starts_;
  h.unclean_starts = unclean_starts_;
  h.calibration_page = static_cast<std::uint8_t>(calibration_page_);
  if (pca_) h.pwm_i2c_errors = pca_->counters().bus_nacks + pca_->counters().bus_errors;
  h.signing = static_cast<std::uint8_t>((publisher_.signing() ? 1u : 0u) | (commands_.accepts_unsigned() ? 0u : 2u));
  h.calibration_id = estimator_.config().calibration_id;
  const auto& watch = estimator_.servo_watch();
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    h.servo_uncommanded_motions[k] = watch.uncommanded_motions(i);
    h.servo_misplacements[k] = watch.misplacements(i);
    if (watch.holds_out(i)) {
      h.servos_held_out = static_cast<std::uint8_t>(h.servos_held_out | (1u << i));
      h.critical = true;
    }
  }
  return h;
}

bool Superloop::set_stream_rates(const StreamRates& rates) {
  if (board_.link != nullptr && !link_fits(config_.estimator.sample_rate_hz, rates, config_.link.status_rate_hz, config_.link.baud,
                                               publisher_.signing()))
    return false;
  publisher_.set_rates(rates);
  return true;
}

}  // namespace driftless::fw
