#include "coast.hpp"

#include <cmath>
#include <algorithm>
#include <numbers>
#include <optional>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace driftless::report {
namespace {

Eigen::Quaterniond level_attitude(const Eigen::Vector3d& specific_force) {
  const double roll = std::atan2(specific_force.y(), specific_force.z());
  const double pitch = std::atan2(-specific_force.x(), std::hypot(specific_force.y(), specific_force.z()));
  return Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// Body-to-level rotation advanced by a body rate held for dt.
void propagate(Eigen::Quaterniond& q, const Eigen::Vector3d& rate, double dt) {
  const double angle = rate.norm() * dt;
  if (angle > 0.0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate / rate.norm()))).normalized();
}

double roll_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(2, 1), r(2, 2));
}
double pitch_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
}
double wrapped(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

Eigen::Vector3d true_rate(const RunData& run, double t_s) {
  if (!run.has_truth()) return Eigen::Vector3d::Zero();
  const auto& w = run.truth[run.truth_index(t_s)].omega_radps;
  return {w[0], w[1], w[2]};
}

// Specific force at the window start: the truth, else the mean corrected accelerometer over 1 s.
Eigen::Vector3d start_force(const RunData& run, double from_s) {
  if (run.has_truth()) {
    const auto& f = run.truth[run.truth_index(from_s)].force_mps2;
    return {f[0], f[1], f[2]};
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& row : run.corrected) {
    if (row.t_s < from_s || row.t_s > from_s + 1.0 || !output_valid(row.flags)) continue;
    sum += Eigen::Vector3d(row.accel_mps2[0], row.accel_mps2[1], row.accel_mps2[2]);
    ++n;
  }
  return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d(0.0, 0.0, 9.80665);
}

// `error_at(k)` is the rate error of sample k (rad/s, body axes) or nullopt when the sample is
// not valid: the previous error is then held (a flip is not a body rotation).
template <typename ErrorAt>
AttitudeTrack integrate(const RunData& run, const std::string& label, const std::vector<double>& t_s, double from_s,
                        double to_s, ErrorAt&& error_at) {
  AttitudeTrack track;
  track.label = label;
  const Eigen::Quaterniond start = level_attitude(start_force(run, from_s));
  Eigen::Quaterniond q_measured = start;
  Eigen::Quaterniond q_true = start;
  Eigen::Vector3d held = Eigen::Vector3d::Zero();
  bool have_previous = false;
  double previous_t = 0.0;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (t_s[k] < from_s || t_s[k] > to_s) continue;
    if (const auto e = error_at(k)) held = *e;
    if (have_previous) {
      const double dt = t_s[k] - previous_t;
      const Eigen::Vector3d w = true_rate(run, t_s[k]);
      propagate(q_true, w, dt);
      propagate(q_measured, w + held, dt);
    }
    have_previous = true;
    previous_t = t_s[k];
    track.t_s.push_back(t_s[k]);
    track.roll_error_rad.push_back(wrapped(roll_of(q_measured) - roll_of(q_true)));
    track.pitch_error_rad.push_back(wrapped(pitch_of(q_measured) - pitch_of(q_true)));
  }
  return track;
}

}  // namespace

CoastResult coast(const RunData& run, const CorrectedGyroSeries& corrected, const RawGyroSeries& raw, double from_s,
                  double duration_s) {
  CoastResult result;
  result.from_s = from_s;
  result.to_s = from_s + duration_s;
  result.tracks.push_back(integrate(run, "DriftLess corrected", corrected.t_s, result.from_s, result.to_s,
                                    [&corrected](std::size_t k) -> std::optional<Eigen::Vector3d> {
                                      if (!corrected.valid[k]) return std::nullopt;
                                      return Eigen::Vector3d(corrected.rate_radps[0][k], corrected.rate_radps[1][k],
                                                             corrected.rate_radps[2][k]);
                                    }));
  for (std::size_t u = 0; u < 2 && !raw.t_s.empty(); ++u) {
    // The raw sensor's own error, as if that sensor alone were fixed in the body (S_i = B) with
    // its turn-on bias calibrated out (in each servo position: raw_gyro_series).
    result.tracks.push_back(integrate(run, fmt::format("raw gyro {}, fixed in the body, turn-on calibrated", u + 1), raw.t_s,
                                      result.from_s, result.to_s,
                                      [&raw, u](std::size_t k) -> std::optional<Eigen::Vector3d> {
                                        if (!raw.valid[u][k]) return std::nullopt;
                                        return Eigen::Vector3d(raw.rate_radps[u][0][k], raw.rate_radps[u][1][k],
                                                               raw.rate_radps[u][2][k]);
                                      }));
  }
  return result;
}

}  // namespace driftless::report
