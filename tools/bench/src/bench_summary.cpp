#include "bench_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "driftless/sim_hal/sensor_presets.hpp"

namespace driftless::bench {
namespace {

constexpr double kDphPerRadps = 3600.0 / sim::units::kRadPerDeg;
constexpr double kMgPerMps2 = 1e3 / sim::units::kStandardGravity_mps2;

struct RmsSum {
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  void add(const ErrorBins& bins, double from_s, double to_s, double scale, double window_s = kWindowS) {
    for (const Eigen::Vector3d& w : window_means(bins, window_s, from_s, to_s)) {
      sum_sq += (w * scale).cwiseAbs2();
      ++n;
    }
  }
  AxisRms result() const {
    AxisRms r;
    r.windows = n;
    if (n > 0) r.rms = (sum_sq / static_cast<double>(n)).cwiseSqrt();
    return r;
  }
};

}  // namespace

CaseSummary summarize(std::span<const RunResult> runs) {
  CaseSummary c;
  if (runs.empty()) return c;
  const RunSpec& first = runs.front().spec;
  c.scenario = first.scenario.name;
  c.preset = first.preset;
  c.variant = first.variant;
  c.calibration = first.calibration_mode;
  c.duration_s = first.duration_s;
  c.converged_after_s = first.converged_after_s;
  c.fault_at_s = runs.front().fault_at_s;
  std::array<RmsSum, kMethodCount> gyro, accel, gyro_long, accel_long;
  std::array<std::array<RmsSum, 2>, 2> bias_gyro, bias_accel;
  std::array<std::array<double, 3>, 2> nees{};  // gyro sum, accel sum, count
  for (const RunResult& r : runs) {
    const double end = r.spec.duration_s;
    if (!r.spec.single_imu) {
      c.seeds.push_back(r.spec.seed);
      c.max_truth_offset_ms = std::max(c.max_truth_offset_ms, r.max_truth_offset_s * 1e3);
      c.max_chip_offset_ms = std::max(c.max_chip_offset_ms, r.max_chip_offset_s * 1e3);
      c.true_motion_unmatched += r.true_motion_unmatched;
      c.step_alarms_before_fault += r.step_alarms_before_fault;
      c.step_alarms_after_fault += r.step_alarms_after_fault;
      if (r.fault_at_s) c.step_alarm_delay_s.push_back(r.step_alarm_delay_s);
      c.pairs += r.pairs;
      c.pairing_drops += r.pairing_drops;
      for (std::size_t d = 0; d < 3; ++d) {
        c.i2c_bytes_per_sample[d] += r.i2c_bytes_per_sample[d];
        c.i2c_transactions_per_sample[d] += r.i2c_transactions_per_sample[d];
      }
      c.gyro_rejected += r.gyro_filter_counts[1];
      c.gyro_recoveries += r.gyro_filter_counts[2];
      c.accel_rejected += r.accel_filter_counts[1];
      c.accel_recoveries += r.accel_filter_counts[2];
      for (std::size_t e = 0; e < 2; ++e) {
        for (std::size_t k = 0; k < 2; ++k) {
          bias_gyro[e][k].add(r.bias[e].gyro[k], r.spec.converged_after_s, end, kDphPerRadps);
          bias_accel[e][k].add(r.bias[e].accel[k], r.spec.converged_after_s, end, kMgPerMps2);
        }
        nees[e][0] += r.bias[e].nees_sum[0];
        nees[e][1] += r.bias[e].nees_sum[1];
        nees[e][2] += r.bias[e].nees_count;
      }
    }
    c.wall_s += r.wall_s;
    for (std::size_t m = 0; m < kMethodCount; ++m) {
      const MethodTrace& t = r.methods[m];
      if (!t.present) continue;
      MethodSummary& s = c.methods[m];
      s.present = true;
      gyro[m].add(t.gyro, r.spec.converged_after_s, end, kDphPerRadps);
      accel[m].add(t.accel, r.spec.converged_after_s, end, kMgPerMps2);
      RmsSum unit_gyro, unit_accel;
      unit_gyro.add(t.gyro, r.spec.converged_after_s, end, kDphPerRadps, kLongWindowS);
      unit_accel.add(t.accel, r.spec.converged_after_s, end, kMgPerMps2, kLongWindowS);
      gyro_long[m].add(t.gyro, r.spec.converged_after_s, end, kDphPerRadps, kLongWindowS);
      accel_long[m].add(t.accel, r.spec.converged_after_s, end, kMgPerMps2, kLongWindowS);
      if (unit_gyro.n > 0) {
        s.unit_gyro_long_dph.push_back(unit_gyro.result().norm());
        s.unit_accel_long_mg.push_back(unit_accel.result().norm());
      }
      const double threshold = kTurnOnThresholdDph / kDphPerRadps;
      const double turn_on_end = r.fault_at_s ? *r.fault_at_s : end;
      s.turn_on_s.push_back(time_to_stay_below(t.gyro, kWindowS, threshold, 0.0, turn_on_end));
      if (r.fault_at_s) {
        // From the first whole bin after the fault.
        const double from = std::ceil(*r.fault_at_s / kBinS) * kBinS;
        const auto after = time_to_stay_below(t.gyro, kWindowS, threshold, from, end);
        s.recovery_s.push_back(after ? std::optional<double>(*after + from - *r.fault_at_s) : std::nullopt);
      }
    }
  }
  const double seeds = static_cast<double>(std::max<std::size_t>(1, c.seeds.size()));
  for (std::size_t d = 0; d < 3; ++d) {
    c.i2c_bytes_per_sample[d] /= seeds;
    c.i2c_transactions_per_sample[d] /= seeds;
  }
  for (std::size_t m = 0; m < kMethodCount; ++m) {
    c.methods[m].gyro_dph = gyro[m].result();
    c.methods[m].accel_mg = accel[m].result();
    c.methods[m].gyro_long_dph = gyro_long[m].result();
    c.methods[m].accel_long_mg = accel_long[m].result();
  }
  for (std::size_t e = 0; e < 2; ++e) {
    for (std::size_t k = 0; k < 2; ++k) {
      c.bias[e].gyro_dph[k] = bias_gyro[e][k].result();
      c.bias[e].accel_mg[k] = bias_accel[e][k].result();
    }
    if (nees[e][2] > 0.0) {
      c.bias[e].nees_gyro = nees[e][0] / nees[e][2];
      c.bias[e].nees_accel = nees[e][1] / nees[e][2];
    }
  }
  return c;
}

std::optional<double> median_time(const std::vector<std::optional<double>>& times) {
  if (times.empty()) return std::nullopt;
  std::vector<double> v;
  for (const auto& t : times) v.push_back(t ? *t : std::numeric_limits<double>::infinity());
  std::sort(v.begin(), v.end());
  const double m = v[(v.size() - 1) / 2];
  if (!std::isfinite(m)) return std::nullopt;
  return m;
}

std::optional<double> max_time(const std::vector<std::optional<double>>& times) {
  double m = 0.0;
  for (const auto& t : times) {
    if (!t) return std::nullopt;
    m = std::max(m, *t);
  }
  if (times.empty()) return std::nullopt;
  return m;
}

}  // namespace driftless::bench
