#include "live_feed.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "output_flag_names.hpp"
#include "driftless/estimator/estimator.hpp"
#include "driftless/firmware/calibration_file.hpp"

namespace driftless::recv {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kDphPerRadps = kDegPerRad * 3600.0;
constexpr double kMgPerMps2 = 1000.0 / 9.80665;

// 7 digits for values; times get 10, so that 40 ms bins stay apart after days of unit time.
void append_number(std::string& out, double x, int digits = 7) {
  if (std::isfinite(x)) {
    fmt::format_to(std::back_inserter(out), "{:.{}g}", x, digits);
  } else {
    out += "null";  // JSON has no NaN; the page draws a gap
  }
}

void append_string(std::string& out, const std::string& text) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  out += '"';
}

// "name":[v(0),v(1),...] for k in [from, to).
template <typename Value>
void append_time_column(std::string& out, std::size_t from, std::size_t to, Value value) {
  out += "\"t_s\":[";
  for (std::size_t k = from; k < to; ++k) {
    if (k != from) out += ',';
    append_number(out, value(k), 10);
  }
  out += ']';
}

// "name":[[axis 0...],[axis 1...],...] with `columns` inner arrays.
template <typename Value>
void append_columns(std::string& out, const char* name, std::size_t columns, std::size_t from, std::size_t to,
                    Value value) {
  out += '"';
  out += name;
  out += "\":[";
  for (std::size_t c = 0; c < columns; ++c) {
    if (c != 0) out += ',';
    out += '[';
    for (std::size_t k = from; k < to; ++k) {
      if (k != from) out += ',';
      append_number(out, value(k, c));
    }
    out += ']';
  }
  out += ']';
}

template <typename Counter>
void append_pair(std::string& out, const char* name, const std::array<Counter, 2>& v) {
  fmt::format_to(std::back_inserter(out), ",\"{}\":[{},{}]", name, v[0], v[1]);
}

double largest(const run::PerSensor3& v, double scale) {
  double m = 0.0;
  for (const run::Vec3& s : v) {
    for (double x : s) m = std::max(m, x * scale);
  }
  return m;
}

}  // namespace

LiveFeed::LiveFeed(std::string source, LiveFeedLimits limits) : source_(std::move(source)), limits_(limits) {}

void LiveFeed::corrected(const run::CorrectedRow& row) {
  const std::lock_guard lock(mutex_);
  if (latest_t_s_ && row.t_s < *latest_t_s_) restart();
  if (bin_.rows > 0 && row.t_s - bin_start_s_ >= limits_.rate_bin_s) close_rate_bin();
  if (bin_.rows == 0) bin_start_s_ = row.t_s;
  ++bin_.rows;
  bin_.t_sum += row.t_s;
  for (std::size_t a = 0; a < 3; ++a) {
    bin_.gyro_sum[a] += row.gyro_radps[a];
    bin_.accel_sum[a] += row.accel_mps2[a];
  }
  latest_t_s_ = row.t_s;
  latest_flags_ = row.flags;
  ++corrected_rows_;
  if ((row.flags & est::output_flags::degraded) != 0) ++degraded_rows_;
}

void LiveFeed::raw(const run::RawRow& row) {
  const std::lock_guard lock(mutex_);
  servo_command_rad_ = row.command_rad;
}

void LiveFeed::bias(const run::BiasRow& row) {
  const std::lock_guard lock(mutex_);
  if (latest_bias_ && row.t_s < latest_bias_->t_s) restart();
  latest_bias_ = row;
  if (!biases_.empty() && row.t_s - biases_.back().t_s < limits_.bias_spacing_s) return;
  biases_.push_back(row);
  if (biases_.size() > limits_.bias_points) {
    biases_.pop_front();
    ++biases_dropped_;
  }
  changed();
}

void LiveFeed::link(const mav::ParserStats& stats, const run::StreamRows& rows) {
  const std::lock_guard lock(mutex_);
  stats_ = stats;
  counts_ = rows.counts();
  status_ = rows.latest_status();
  const Clock::time_point now = Clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - rate_clock_).count();
  if (elapsed_s >= 1.0) {
    frames_per_s_ = static_cast<double>(stats.frames_ok - frames_at_rate_clock_) / elapsed_s;
    rate_clock_ = now;
    frames_at_rate_clock_ = stats.frames_ok;
  }
  changed();
}

void LiveFeed::end(const std::string& reason) {
  const std::lock_guard lock(mutex_);
  if (bin_.rows > 0) close_rate_bin();
  ended_ = reason;
  frames_per_s_ = 0.0;
  changed();
}

void LiveFeed::restart() {
  // The unit's clock went back: it restarted. A plot's time axis must not turn back, so the
  // histories start again; the page sees a new epoch and clears its own.
  rates_.clear();
  biases_.clear();
  rates_dropped_ = 0;
  biases_dropped_ = 0;
  bin_ = {};
  latest_bias_.reset();
  latest_t_s_.reset();  // so that the next row of the other kind does not see a second restart
  ++epoch_;
}

void LiveFeed::close_rate_bin() {
  RatePoint p{};
  const double n = static_cast<double>(bin_.rows);
  p.t_s = bin_.t_sum / n;
  for (std::size_t a = 0; a < 3; ++a) {
    p.gyro_radps[a] = bin_.gyro_sum[a] / n;
    p.accel_mps2[a] = bin_.accel_sum[a] / n;
  }
  p.servo_command_rad = servo_command_rad_;
  rates_.push_back(p);
  if (rates_.size() > limits_.rate_points) {
    rates_.pop_front();
    ++rates_dropped_;
  }
  bin_ = {};
  changed();
}

void LiveFeed::changed() {
  ++version_;
  news_.notify_all();
}

void LiveFeed::release_waiters() {
  const std::lock_guard lock(mutex_);
  released_ = true;
  news_.notify_all();
}

bool LiveFeed::wait_for_news(const LiveCursor& cursor, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return news_.wait_for(lock, timeout, [&] { return released_ || version_ != cursor.seen_version; });
}

std::string LiveFeed::update_json(LiveCursor& cursor) const {
  const std::lock_guard lock(mutex_);
  if (cursor.epoch != epoch_) {
    cursor = LiveCursor{};
    cursor.epoch = epoch_;
  }
  std::string out;
  fmt::format_to(std::back_inserter(out), "{{\"epoch\":{},", epoch_);

  const std::size_t rate_from =
      static_cast<std::size_t>(std::max(cursor.next_rate, rates_dropped_) - rates_dropped_);
  const std::size_t rate_to = rates_.size();
  out += "\"rates\":{";
  append_time_column(out, rate_from, rate_to, [&](std::size_t k) { return rates_[k].t_s; });
  out += ',';
  append_columns(out, "gyro_dps", 3, rate_from, rate_to,
                 [&](std::size_t k, std::size_t a) { return rates_[k].gyro_radps[a] * kDegPerRad; });
  out += ',';
  append_columns(out, "accel_mps2", 3, rate_from, rate_to,
                 [&](std::size_t k, std::size_t a) { return rates_[k].accel_mps2[a]; });
  out += ',';
  append_columns(out, "servo_command_deg", 2, rate_from, rate_to,
                 [&](std::size_t k, std::size_t i) { return rates_[k].servo_command_rad[i] * kDegPerRad; });
  out += "},";

  const std::size_t bias_from =
      static_cast<std::size_t>(std::max(cursor.next_bias, biases_dropped_) - biases_dropped_);
  const std::size_t bias_to = biases_.size();
  // Six columns per quantity: sensor 1 x y z, then sensor 2 x y z, each in its own frame S_i.
  const auto per_sensor = [&](const run::PerSensor3 run::BiasRow::*field, double scale) {
    return [this, field, scale](std::size_t k, std::size_t c) { return (biases_[k].*field)[c / 3][c % 3] * scale; };
  };
  out += "\"biases\":{";
  append_time_column(out, bias_from, bias_to, [&](std::size_t k) { return biases_[k].t_s; });
  out += ',';
  append_columns(out, "gyro_bias_dph", 6, bias_from, bias_to, per_sensor(&run::BiasRow::gyro_bias_radps, kDphPerRadps));
  out += ',';
  append_columns(out, "gyro_sigma_dph", 6, bias_from, bias_to, per_sensor(&run::BiasRow::gyro_sigma_radps, kDphPerRadps));
  out += ',';
  append_columns(out, "accel_bias_mg", 6, bias_from, bias_to, per_sensor(&run::BiasRow::accel_bias_mps2, kMgPerMps2));
  out += ',';
  append_columns(out, "accel_sigma_mg", 6, bias_from, bias_to, per_sensor(&run::BiasRow::accel_sigma_mps2, kMgPerMps2));
  out += "},\"state\":";
  out += state_json();
  out += '}';

  cursor.next_rate = rates_dropped_ + rate_to;
  cursor.next_bias = biases_dropped_ + bias_to;
  cursor.seen_version = version_;
  return out;
}

std::string LiveFeed::state_json() const {
  std::string out = "{\"source\":";
  append_string(out, source_);
  out += ",\"t_s\":";
  append_number(out, latest_t_s_.value_or(std::nan("")), 10);
  const std::uint16_t flags = latest_flags_.value_or(status_ ? status_->output_flags : 0);
  out += ",\"flags\":";
  if (latest_flags_ || status_) {
    append_string(out, notable_flag_names(flags));
  } else {
    out += "null";
  }
  fmt::format_to(std::back_inserter(out), ",\"output_flags\":{},\"corrected_rows\":{},\"degraded_rows\":{}", flags,
                 corrected_rows_, degraded_rows_);
  if (status_) {
    const mav::msg::DriftlessStatus& s = *status_;
    out += ",\"calibration\":";
    append_string(out, s.calibration_id == 0 ? std::string("uncalibrated") : fw::format_calibration_id(s.calibration_id));
    fmt::format_to(std::back_inserter(out),
                   ",\"schedule_state\":{},\"rotation_enabled\":{},\"servos_held_out\":{},\"gyro_updates\":{},"
                   "\"accel_updates\":{},\"gyro_rejected_updates\":{},\"accel_rejected_updates\":{},\"loop_overruns\":{}",
                   s.schedule_state, s.rotation_enabled != 0 ? "true" : "false", s.servos_held_out, s.gyro_updates,
                   s.accel_updates, s.gyro_rejected_updates, s.accel_rejected_updates, s.loop_overruns);
  } else {
    out += ",\"calibration\":null,\"schedule_state\":null,\"rotation_enabled\":null,\"servos_held_out\":null";
  }
  if (latest_bias_) {
    const double gyro_sigma_dph = largest(latest_bias_->gyro_sigma_radps, kDphPerRadps);
    const double accel_sigma_mg = largest(latest_bias_->accel_sigma_mps2, kMgPerMps2);
    const bool converged = gyro_sigma_dph <= kConvergedGyroSigmaDph && accel_sigma_mg <= kConvergedAccelSigmaMg;
    out += ",\"largest_gyro_sigma_dph\":";
    append_number(out, gyro_sigma_dph);
    out += ",\"largest_accel_sigma_mg\":";
    append_number(out, accel_sigma_mg);
    fmt::format_to(std::back_inserter(out), ",\"converged\":{}", converged ? "true" : "false");
  } else {
    out += ",\"largest_gyro_sigma_dph\":null,\"largest_accel_sigma_mg\":null,\"converged\":false";
  }
  fmt::format_to(std::back_inserter(out), ",\"converged_gyro_sigma_dph\":{},\"converged_accel_sigma_mg\":{}",
                 kConvergedGyroSigmaDph, kConvergedAccelSigmaMg);

  out += ",\"link\":{\"frames_per_s\":";
  append_number(out, frames_per_s_);
  fmt::format_to(std::back_inserter(out),
                 ",\"frames\":{},\"crc_errors\":{},\"length_errors\":{},\"sequence_gaps\":{},\"bytes_dropped\":{},"
                 "\"unknown_messages\":{},\"raw_sequence_gaps\":{},\"samples_before_first\":",
                 stats_.frames_ok, stats_.crc_errors, stats_.length_errors, stats_.sequence_gaps, stats_.bytes_dropped,
                 stats_.unknown_messages, counts_.raw_sequence_gaps);
  if (counts_.first_sample_seq) {
    fmt::format_to(std::back_inserter(out), "{}", *counts_.first_sample_seq);
  } else {
    out += "null";
  }
  if (status_) {
    const mav::msg::DriftlessStatus& s = *status_;
    fmt::format_to(std::back_inserter(out), ",\"tx_frames_dropped\":{},\"pairing_drops\":{}", s.tx_frames_dropped,
                   s.pairing_drops);
    append_pair(out, "i2c_errors", s.i2c_errors);
    append_pair(out, "fifo_overflows", s.fifo_overflows);
    append_pair(out, "sensor_resets", s.sensor_resets);
  }
  out += "},\"ended\":";
  if (ended_) {
    append_string(out, *ended_);
  } else {
    out += "null";
  }
  out += '}';
  return out;
}

}  // namespace driftless::recv
