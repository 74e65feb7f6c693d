#include "status_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <numbers>
#include <utility>

#include "driftless/firmware/calibration_file.hpp"
#include "output_flag_names.hpp"

namespace driftless::recv {
namespace {

constexpr double kDegPerHourPerRadPerSecond = 180.0 / std::numbers::pi * 3600.0;
constexpr double kMilliGPerMps2 = 1000.0 / 9.80665;
constexpr auto kRedrawInterval = std::chrono::milliseconds(250);

std::string triple(const run::Vec3& v, double scale, const char* format) {
  std::string out;
  char cell[32];
  for (double x : v) {
    std::snprintf(cell, sizeof cell, format, x * scale);
    out += cell;
  }
  return out;
}

double largest(const run::PerSensor3& v) {
  double m = 0.0;
  for (const run::Vec3& s : v) {
    for (double x : s) m = std::max(m, x);
  }
  return m;
}

}  // namespace

std::string status_text(double frames_per_s, const mav::ParserStats& stats, const run::StreamRows& rows) {
  char head[160];
  std::snprintf(head, sizeof head, "%7.0f frames/s  frames %llu  crc %llu  gaps %llu", frames_per_s,
                static_cast<unsigned long long>(stats.frames_ok), static_cast<unsigned long long>(stats.crc_errors),
                static_cast<unsigned long long>(stats.sequence_gaps));
  std::string text = head;
  if (const auto t_usec = rows.latest_sample_usec()) {
    char t[32];
    std::snprintf(t, sizeof t, "  t %.1f s", static_cast<double>(*t_usec) * 1e-6);
    text += t;
  }
  if (const auto& status = rows.latest_status()) {
    text += "  flags " + notable_flag_names(status->output_flags);
    text += status->calibration_id == 0 ? std::string("  uncalibrated") : "  cal " + fw::format_calibration_id(status->calibration_id);
  }
  if (const auto& b = rows.latest_bias()) {
    char sigma[64];
    std::snprintf(sigma, sizeof sigma, "  σ ≤ %.1f °/h %.2f mg", largest(b->gyro_sigma_radps) * kDegPerHourPerRadPerSecond,
                  largest(b->accel_sigma_mps2) * kMilliGPerMps2);
    text += sigma;
    text += "  bg1" + triple(b->gyro_bias_radps[0], kDegPerHourPerRadPerSecond, " %+.0f");
    text += " bg2" + triple(b->gyro_bias_radps[1], kDegPerHourPerRadPerSecond, " %+.0f") + " °/h";
    text += "  ba1" + triple(b->accel_bias_mps2[0], kMilliGPerMps2, " %+.1f");
    text += " ba2" + triple(b->accel_bias_mps2[1], kMilliGPerMps2, " %+.1f") + " mg";
  } else {
    text += "  (no bias estimate yet)";
  }
  return text;
}

StatusLine::StatusLine() : enabled_(::isatty(STDERR_FILENO) == 1), last_draw_(Clock::now()) {}

void StatusLine::update(const mav::ParserStats& stats, const run::StreamRows& rows, bool force) {
  // What the unit says (a board that cannot start says why every second): each new text once, on a
  // line of its own, whether or not the status line is drawn.
  const std::vector<run::UnitMessage>& messages = rows.counts().unit_messages;
  for (; messages_shown_ < messages.size(); ++messages_shown_) {
    const run::UnitMessage& m = messages[messages_shown_];
    const std::string_view severity = mav::to_string(m.severity);
    std::fprintf(stderr, "%sdriftless-recv: the unit says (%.*s): %s%s\n", enabled_ && drawn_ ? "\r\033[K" : "",
                 static_cast<int>(severity.size()), severity.data(), m.text.c_str(), m.complete ? "" : " [part of it lost]");
    drawn_ = false;
  }
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (!force && now - last_draw_ < kRedrawInterval) return;
  const double elapsed_s = std::chrono::duration<double>(now - last_draw_).count();
  const double rate = elapsed_s > 0.0 ? static_cast<double>(stats.frames_ok - frames_at_last_draw_) / elapsed_s : 0.0;
  last_draw_ = now;
  frames_at_last_draw_ = stats.frames_ok;
  std::fprintf(stderr, "\r\033[K%s", status_text(rate, stats, rows).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void StatusLine::close() {
  if (enabled_ && drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace driftless::recv
