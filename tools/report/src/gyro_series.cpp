#include "gyro_series.hpp"

#include <cmath>

namespace driftless::report {

RawGyroSeries raw_gyro_series(const RunData& run, const est::Geometry& geometry, double turn_on_s) {
  RawGyroSeries s;
  s.turn_on_s = turn_on_s;
  const std::size_t n = run.raw.size();
  s.t_s.assign(n, 0.0);
  for (int i = 0; i < 2; ++i) {
    const auto u = static_cast<std::size_t>(i);
    s.valid[u].assign(n, false);
    for (auto& axis : s.rate_radps[u]) axis.assign(n, 0.0);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const run::RawRow& row = run.raw[k];
    s.t_s[k] = row.t_s;
    Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();
    if (run.has_truth()) {
      const auto& t = run.truth[run.truth_index(row.t_s)].omega_radps;
      omega_b = {t[0], t[1], t[2]};
    }
    for (int i = 0; i < 2; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const Eigen::Vector3d in_sensor = est::sensor_to_body(geometry, i, row.command_rad[u]).transpose() * omega_b;
      for (std::size_t a = 0; a < 3; ++a) s.rate_radps[u][a][k] = row.gyro_radps[u][a] - in_sensor[static_cast<Eigen::Index>(a)];
      s.valid[u][k] = sensor_settled(run.raw_flags[k], i);
    }
  }
  // Turn-on bias per servo position: the mean over the first turn_on_s of the sensor's settled
  // samples in that position.
  const auto position = [&run](std::size_t k, std::size_t u) -> std::size_t { return run.raw[k].command_rad[u] >= 0.0 ? 1 : 0; };
  for (std::size_t u = 0; u < 2; ++u) {
    for (std::size_t p = 0; p < 2; ++p) {
      double first = 0.0;
      bool started = false;
      std::array<double, 3> sum{};
      std::size_t count = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (!s.valid[u][k] || position(k, u) != p) continue;
        if (!started) first = s.t_s[k];
        started = true;
        if (s.t_s[k] > first + turn_on_s) break;
        for (std::size_t a = 0; a < 3; ++a) sum[a] += s.rate_radps[u][a][k];
        ++count;
      }
      for (std::size_t a = 0; a < 3; ++a) s.turn_on_bias_radps[u][p][a] = count > 0 ? sum[a] / static_cast<double>(count) : 0.0;
    }
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t a = 0; a < 3; ++a) s.rate_radps[u][a][k] -= s.turn_on_bias_radps[u][position(k, u)][a];
    }
  }
  return s;
}

CorrectedGyroSeries corrected_gyro_series(const RunData& run) {
  CorrectedGyroSeries s;
  s.truth_removed = run.has_truth();
  s.converged_t_s = run.converged_t_s();
  const std::size_t n = run.corrected.size();
  s.t_s.assign(n, 0.0);
  s.valid.assign(n, false);
  for (auto& axis : s.rate_radps) axis.assign(n, 0.0);
  for (auto& axis : s.accel_mps2) axis.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const run::CorrectedRow& row = run.corrected[k];
    s.t_s[k] = row.t_s;
    s.valid[k] = output_valid(row.flags);
    run::Vec3 omega{};
    run::Vec3 force{};
    if (run.has_truth()) {
      const run::TruthRow& t = run.truth[run.truth_index(row.t_s)];
      omega = t.omega_radps;
      force = t.force_mps2;
    }
    for (std::size_t a = 0; a < 3; ++a) {
      s.rate_radps[a][k] = row.gyro_radps[a] - omega[a];
      s.accel_mps2[a][k] = row.accel_mps2[a] - force[a];
    }
  }
  return s;
}

}  // namespace driftless::report
