#pragma once
// What driftless-recv --serve shows: the stream as the browser page plots it. The receive loop
// writes rows and link counters in; the web server's threads read updates out, each client from
// its own cursor, so a page that connects late gets the history it missed and then only news.
//
// Corrected rates are averaged into short bins (a browser does not need 200 Hz to show a turn);
// bias estimates are kept at a coarser spacing for longer. Both histories are bounded, so a
// receiver left running for days keeps a bounded footprint; what falls off the end of a history
// only leaves the plot, never the recording.
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/mavlink/parser.hpp"
#include "driftless/runfiles/stream_rows.hpp"

namespace driftless::recv {

// Where one client is in the feed: the next point of each history it has not seen yet.
struct LiveCursor {
  std::uint64_t next_rate = 0;
  std::uint64_t next_bias = 0;
  std::uint64_t seen_version = 0;  // the feed's version at the client's last update
  std::uint64_t epoch = 0;         // the feed's epoch those refer to (a new one at a unit restart)
};

struct LiveFeedLimits {
  double rate_bin_s = 0.04;         // 25 points per second
  std::size_t rate_points = 7500;   // 300 s of corrected rates
  double bias_spacing_s = 0.5;      // the unit sends 10 Hz; the page keeps 2 Hz
  std::size_t bias_points = 7200;   // one hour of bias estimates
};

// When the page calls the filters converged: every bias σ of both sensors at or below these.
// Measured on the calibrated simulated lab unit (docs/tools.md): the largest gyro σ is below
// 10 °/h after 20 s and settles at 4.6 °/h; the largest accelerometer σ passes 0.5 mg after about
// 3 minutes. Uncalibrated (σ of mg for ever) the page never says converged, and should not.
inline constexpr double kConvergedGyroSigmaDph = 10.0;
inline constexpr double kConvergedAccelSigmaMg = 0.5;

class LiveFeed final : public run::RowSink {
 public:
  explicit LiveFeed(std::string source, LiveFeedLimits limits = {});

  void corrected(const run::CorrectedRow& row) override;
  void bias(const run::BiasRow& row) override;
  void raw(const run::RawRow& row) override;
  // The link counters and the latest DRIFTLESS_STATUS, after each batch of received frames.
  void link(const mav::ParserStats& stats, const run::StreamRows& rows);
  // The stream ended (file done, port closed, stopped): the page says so and why.
  void end(const std::string& reason);

  // Ends every wait_for_news now and from then on (the server is stopping).
  void release_waiters();
  // Waits until the feed holds something the client has not seen, or `timeout` passes.
  bool wait_for_news(const LiveCursor& cursor, std::chrono::milliseconds timeout) const;
  // One update for the page, as a JSON object: the points after `cursor` and the current state.
  // Advances `cursor` past what it returns.
  [[nodiscard]] std::string update_json(LiveCursor& cursor) const;

 private:
  struct RatePoint {
    double t_s;
    run::Vec3 gyro_radps;
    run::Vec3 accel_mps2;
    std::array<double, 2> servo_command_rad;  // the latest commands when the bin closed
  };
  struct RateBin {
    std::size_t rows = 0;
    double t_sum = 0.0;
    run::Vec3 gyro_sum{};
    run::Vec3 accel_sum{};
  };
  using Clock = std::chrono::steady_clock;

  void restart();         // with mutex_ held
  void close_rate_bin();  // with mutex_ held
  void changed();         // with mutex_ held
  [[nodiscard]] std::string state_json() const;  // with mutex_ held

  const std::string source_;
  const LiveFeedLimits limits_;
  mutable std::mutex mutex_;
  mutable std::condition_variable news_;
  std::uint64_t version_ = 0;
  std::uint64_t epoch_ = 0;
  bool released_ = false;

  RateBin bin_;
  double bin_start_s_ = 0.0;
  std::array<double, 2> servo_command_rad_{};
  std::deque<RatePoint> rates_;
  std::uint64_t rates_dropped_ = 0;  // points that fell off the front of the history
  std::deque<run::BiasRow> biases_;
  std::uint64_t biases_dropped_ = 0;
  std::optional<run::BiasRow> latest_bias_;

  std::optional<double> latest_t_s_;
  std::optional<std::uint16_t> latest_flags_;
  std::uint64_t corrected_rows_ = 0;
  std::uint64_t degraded_rows_ = 0;
  mav::ParserStats stats_{};
  run::StreamRowCounts counts_{};
  std::optional<mav::msg::DriftlessStatus> status_;
  std::optional<std::string> ended_;

  Clock::time_point rate_clock_ = Clock::now();
  std::uint64_t frames_at_rate_clock_ = 0;
  double frames_per_s_ = 0.0;
};

}  // namespace driftless::recv
