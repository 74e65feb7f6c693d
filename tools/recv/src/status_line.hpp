#pragma once
// The live one-line status driftless-recv shows on a terminal: frame rate, frames, CRC errors,
// sequence gaps, the unit's time, the notable output flags and the calibration (from the latest
// DRIFTLESS_STATUS), the largest bias σ and the latest bias estimates in °/h (gyro) and mg
// (accelerometer). Above it, each new text the unit sends (STATUSTEXT).
#include <chrono>
#include <cstdint>
#include <string>

#include "driftless/mavlink/parser.hpp"
#include "driftless/runfiles/stream_rows.hpp"

namespace driftless::recv {

[[nodiscard]] std::string status_text(double frames_per_s, const mav::ParserStats& stats, const run::StreamRows& rows);

// Redraws the line on stderr at most every `interval`, and only when stderr is a terminal.
class StatusLine {
 public:
  StatusLine();
  void update(const mav::ParserStats& stats, const run::StreamRows& rows, bool force = false);
  // Ends the line so that what follows starts on a fresh one.
  void close();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point last_draw_;
  std::uint64_t frames_at_last_draw_ = 0;
  std::size_t messages_shown_ = 0;  // of StreamRowCounts::unit_messages
};

}  // namespace driftless::recv
