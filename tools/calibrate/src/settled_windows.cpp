#include "settled_windows.hpp"

#include <algorithm>
#include <cmath>

#include "driftless/estimator/settle_tracker.hpp"

namespace driftless::cal {
namespace {

double median_interval(const std::vector<run::RawRow>& rows) {
  std::vector<double> dt;
  dt.reserve(rows.size());
  for (std::size_t k = 1; k < rows.size(); ++k) dt.push_back(rows[k].t_s - rows[k - 1].t_s);
  if (dt.empty()) return 0.0;
  auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  return *mid;
}

Eigen::Vector3d vec(const run::Vec3& v) { return {v[0], v[1], v[2]}; }

// Sums relative to the first sample, so the spread of a 20 °/s bias is not lost to cancellation.
struct Accumulator {
  std::size_t count = 0;
  std::size_t first_row = 0;
  double t_sum = 0.0;
  double command = 0.0;
  Eigen::Vector3d gyro_ref = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ref = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_sq = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sq = Eigen::Vector3d::Zero();

  void start(std::size_t row, double cmd, const Eigen::Vector3d& g, const Eigen::Vector3d& a) {
    count = 0;
    first_row = row;
    t_sum = 0.0;
    command = cmd;
    gyro_ref = g;
    accel_ref = a;
    gyro_sum = gyro_sq = accel_sum = accel_sq = Eigen::Vector3d::Zero();
  }
  void add(double t, const Eigen::Vector3d& g, const Eigen::Vector3d& a) {
    const Eigen::Vector3d dg = g - gyro_ref;
    const Eigen::Vector3d da = a - accel_ref;
    ++count;
    t_sum += t;
    gyro_sum += dg;
    gyro_sq += dg.cwiseProduct(dg);
    accel_sum += da;
    accel_sq += da.cwiseProduct(da);
  }
  SettledWindow finish(int sensor, std::size_t last_row) const {
    const double n = static_cast<double>(count);
    SettledWindow w;
    w.sensor = sensor;
    w.t_s = t_sum / n;
    w.command_rad = command;
    const Eigen::Vector3d gyro_mean = gyro_sum / n;
    const Eigen::Vector3d accel_mean = accel_sum / n;
    w.gyro_radps = gyro_ref + gyro_mean;
    w.accel_mps2 = accel_ref + accel_mean;
    w.gyro_spread_radps = std::sqrt(std::max(0.0, (gyro_sq / n - gyro_mean.cwiseProduct(gyro_mean)).sum() / 3.0));
    w.accel_spread_mps2 = std::sqrt(std::max(0.0, (accel_sq / n - accel_mean.cwiseProduct(accel_mean)).sum() / 3.0));
    w.first_row = first_row;
    w.last_row = last_row;
    return w;
  }
};

}  // namespace

SettledRecording settled_windows(const Recording& recording, double settle_s, double window_s) {
  SettledRecording out;
  const std::vector<run::RawRow>& rows = recording.rows;
  out.sample_interval_s = median_interval(rows);
  out.settled.resize(rows.size());
  est::SettleTracker tracker(settle_s);
  for (std::size_t k = 0; k < rows.size(); ++k) out.settled[k] = tracker.update(rows[k].t_s, rows[k].command_rad);
  if (out.sample_interval_s <= 0.0) return out;
  const auto per_window = static_cast<std::size_t>(std::max(1L, std::lround(window_s / out.sample_interval_s)));
  const double max_gap_s = 2.5 * out.sample_interval_s;

  for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
    const auto i = static_cast<std::size_t>(sensor);
    Accumulator acc;
    bool open = false;
    // A dwell is one servo move's landing: it ends with a new command or an unsettled stretch,
    // not with a gap in the data (the servo holds through a lost sample).
    int dwell = 0;
    bool moved = true;
    double dwell_command = 0.0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const run::RawRow& row = rows[k];
      const Eigen::Vector3d g = vec(row.gyro_radps[i]);
      const Eigen::Vector3d a = vec(row.accel_mps2[i]);
      const bool usable = out.settled[k][i] && g.allFinite() && a.allFinite();
      if (!out.settled[k][i] || row.command_rad[i] != dwell_command) moved = true;
      if (usable && moved) {
        ++dwell;
        moved = false;
        dwell_command = row.command_rad[i];
      }
      const bool continues = open && usable && row.command_rad[i] == acc.command &&
                             row.t_s - rows[k - 1].t_s <= max_gap_s;
      if (!continues) {
        open = usable;
        if (usable) acc.start(k, row.command_rad[i], g, a);
      }
      if (!open) continue;
      acc.add(row.t_s, g, a);
      if (acc.count == per_window) {
        out.windows.push_back(acc.finish(sensor, k));
        out.windows.back().dwell = dwell;
        open = false;
      }
    }
  }
  return out;
}

}  // namespace driftless::cal
