#include "driftless/sim_hal/rotary_table_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "driftless/sim_hal/motion_profile.hpp"
#include "smoothstep.hpp"

namespace driftless::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }
bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

// Table angles the swing visits: 0, +A, −A, +A, …, 0.
std::vector<double> swing_waypoints(const RotaryTableProcedure& p) {
  std::vector<double> points{0.0};
  for (int k = 1; k < p.swing_legs; ++k) points.push_back((k % 2 == 1 ? 1.0 : -1.0) * p.swing_amplitude_rad);
  points.push_back(0.0);
  return points;
}

// A rate change r0 → r1 along the smoothstep over `duration`: how far the table turns before
// and after the rate passes through zero (the waypoint), as unsigned angles.
struct TransitionSplit {
  double before_rad;
  double after_rad;
};

TransitionSplit split_at_zero_rate(double r0, double r1, double duration) {
  // Starting from rest the waypoint is the transition's start, stopping it is its end, a
  // reversal between opposite rates of equal size crosses zero half-way (the smoothstep is
  // point-symmetric about x = 1/2).
  const double x0 = (r0 == 0.0) ? 0.0 : (r1 == 0.0 ? 1.0 : 0.5);
  const double before = duration * (r0 * x0 + (r1 - r0) * smooth::integral(x0));
  const double total = duration * 0.5 * (r0 + r1);
  return {std::abs(before), std::abs(total - before)};
}

std::vector<SwingRatePiece> build_swing(const RotaryTableProcedure& p) {
  const std::vector<double> points = swing_waypoints(p);
  const std::size_t legs = points.size() - 1;
  std::vector<double> leg_rate(legs);
  for (std::size_t k = 0; k < legs; ++k) leg_rate[k] = (points[k + 1] > points[k] ? 1.0 : -1.0) * p.swing_rate_radps;

  std::vector<SwingRatePiece> pieces;
  double t = 0.0;
  double angle = 0.0;
  auto append = [&](double duration, double r0, double r1) {
    pieces.push_back({t, duration, r0, r1, angle});
    t += duration;
    angle += duration * 0.5 * (r0 + r1);
  };
  for (std::size_t j = 0; j <= legs; ++j) {
    const double r0 = j == 0 ? 0.0 : leg_rate[j - 1];
    const double r1 = j == legs ? 0.0 : leg_rate[j];
    const double duration = p.turnaround_s * std::abs(r1 - r0) / (2.0 * p.swing_rate_radps);
    append(duration, r0, r1);
    if (j == legs) break;
    const double next_r1 = j + 1 == legs ? 0.0 : leg_rate[j + 1];
    const double next_duration = p.turnaround_s * std::abs(next_r1 - r1) / (2.0 * p.swing_rate_radps);
    const double covered = split_at_zero_rate(r0, r1, duration).after_rad +
                           split_at_zero_rate(r1, next_r1, next_duration).before_rad;
    const double hold_s = (std::abs(points[j + 1] - points[j]) - covered) / p.swing_rate_radps;
    if (!(hold_s >= 0.0))
      throw std::invalid_argument("rotary table: turnaround_s too long for the swing amplitude and rate");
    append(hold_s, r1, r1);
  }
  return pieces;
}

}  // namespace

std::vector<TableOrientation> default_table_orientations() {
  return {
      // Sensor 2's G_yy is seen only with gravity along body z, and a level unit cannot estimate
      // it in use: these two rests are three times the others (docs/results.md, "Where the rig's
      // time goes").
      {"+z up", 0.0, 0.0, 0.0, 600.0},                 {"-z up", 180.0 * kDeg, 0.0, 0.0, 600.0},
      {"+x up", 0.0, -90.0 * kDeg, 0.0, std::nullopt}, {"-x up", 0.0, 90.0 * kDeg, 0.0, std::nullopt},
      {"+y up", 90.0 * kDeg, 0.0, 0.0, std::nullopt},  {"-y up", -90.0 * kDeg, 0.0, 0.0, std::nullopt},
  };
}

void validate(const RotaryTableProcedure& p) {
  if (p.orientations.empty()) throw std::invalid_argument("rotary table: needs at least one orientation");
  for (const TableOrientation& o : p.orientations) {
    if (!std::isfinite(o.roll_rad) || !std::isfinite(o.pitch_rad) || !std::isfinite(o.yaw_rad))
      throw std::invalid_argument("rotary table: orientation '" + o.name + "' has a non-finite angle");
    if (o.rest_s && !finite_non_negative(*o.rest_s))
      throw std::invalid_argument("rotary table: orientation '" + o.name + "' has a rest_s that is not >= 0");
  }
  if (!finite_non_negative(p.lead_in_s) || !finite_non_negative(p.rest_s))
    throw std::invalid_argument("rotary table: lead_in_s and rest_s must be >= 0");
  if (!finite_positive(p.swing_rate_radps) || !finite_positive(p.swing_amplitude_rad))
    throw std::invalid_argument("rotary table: swing rate and amplitude must be > 0");
  if (!finite_positive(p.turnaround_s) || !finite_positive(p.reorient_s))
    throw std::invalid_argument("rotary table: turnaround_s and reorient_s must be > 0");
  if (p.swing_legs < 2) throw std::invalid_argument("rotary table: swing_legs must be >= 2");
  (void)build_swing(p);
}

double rest_duration_s(const RotaryTableProcedure& procedure, int orientation) {
  const TableOrientation& o = procedure.orientations.at(static_cast<std::size_t>(orientation));
  return o.rest_s.value_or(procedure.rest_s);
}

std::vector<SwingRatePiece> swing_rate_profile(const RotaryTableProcedure& procedure) {
  validate(procedure);
  return build_swing(procedure);
}

double swing_duration_s(const RotaryTableProcedure& procedure) {
  const std::vector<SwingRatePiece> pieces = swing_rate_profile(procedure);
  return pieces.back().start_s + pieces.back().duration_s;
}

std::vector<ProcedureSegment> procedure_timeline(const RotaryTableProcedure& procedure) {
  const double swing_s = swing_duration_s(procedure);
  std::vector<ProcedureSegment> out;
  double t = 0.0;
  auto append = [&](ProcedureSegmentKind kind, int orientation, double duration) {
    if (duration <= 0.0) return;
    out.push_back({kind, orientation, t, t + duration});
    t += duration;
  };
  append(ProcedureSegmentKind::lead_in, 0, procedure.lead_in_s);
  const int count = static_cast<int>(procedure.orientations.size());
  for (int k = 0; k < count; ++k) {
    append(ProcedureSegmentKind::rest, k, rest_duration_s(procedure, k));
    append(ProcedureSegmentKind::swing, k, swing_s);
    if (k + 1 < count) append(ProcedureSegmentKind::reorient, k, procedure.reorient_s);
  }
  return out;
}

double procedure_duration_s(const RotaryTableProcedure& procedure) {
  const std::vector<ProcedureSegment> timeline = procedure_timeline(procedure);
  return timeline.back().end_s;
}

std::vector<ConstantRateWindow> constant_rate_windows(const RotaryTableProcedure& procedure) {
  const std::vector<SwingRatePiece> pieces = swing_rate_profile(procedure);
  std::vector<ConstantRateWindow> out;
  for (const ProcedureSegment& segment : procedure_timeline(procedure)) {
    if (segment.kind != ProcedureSegmentKind::swing) continue;
    for (const SwingRatePiece& piece : pieces) {
      if (piece.rate_from_radps != piece.rate_to_radps || piece.rate_from_radps == 0.0 || piece.duration_s <= 0.0)
        continue;
      out.push_back({segment.orientation, segment.start_s + piece.start_s,
                     segment.start_s + piece.start_s + piece.duration_s, piece.rate_from_radps});
    }
  }
  return out;
}

const char* to_string(ProcedureSegmentKind kind) {
  switch (kind) {
    case ProcedureSegmentKind::lead_in: return "lead-in";
    case ProcedureSegmentKind::rest: return "rest";
    case ProcedureSegmentKind::swing: return "swing";
    case ProcedureSegmentKind::reorient: return "reorient";
  }
  return "unknown";
}

// ---- RotaryTableKinematics -------------------------------------------------------------------

RotaryTableKinematics::RotaryTableKinematics(const RotaryTableProcedure& procedure)
    : procedure_(procedure), timeline_(procedure_timeline(procedure)), swing_pieces_(build_swing(procedure)) {
  for (const TableOrientation& o : procedure_.orientations) {
    const Eigen::Quaterniond q = attitude_from_euler(o.roll_rad, o.pitch_rad, o.yaw_rad);
    orientation_attitude_.push_back(q);
    up_in_b_.push_back(q.conjugate() * Eigen::Vector3d::UnitZ());
  }
  for (std::size_t k = 0; k + 1 < orientation_attitude_.size(); ++k) {
    Eigen::Quaterniond relative = orientation_attitude_[k].conjugate() * orientation_attitude_[k + 1];
    if (relative.w() < 0.0) relative.coeffs() = -relative.coeffs();  // the shorter way round
    const Eigen::AngleAxisd turn(relative);
    reorient_angle_rad_.push_back(turn.angle());
    reorient_axis_b_.push_back(turn.angle() > 0.0 ? turn.axis() : Eigen::Vector3d::UnitZ());
  }
}

Eigen::Vector3d RotaryTableKinematics::swing_state(double tau_s) const {
  const auto after = std::upper_bound(swing_pieces_.begin(), swing_pieces_.end(), tau_s,
                                      [](double t, const SwingRatePiece& p) { return t < p.start_s; });
  if (after == swing_pieces_.begin()) return Eigen::Vector3d::Zero();
  const SwingRatePiece& piece = *(after - 1);
  const double tau = tau_s - piece.start_s;
  if (tau >= piece.duration_s) {  // past the last piece: stopped where it ended
    const double end_angle = piece.angle_at_start_rad + piece.duration_s * 0.5 * (piece.rate_from_radps + piece.rate_to_radps);
    return {end_angle, piece.rate_to_radps, 0.0};
  }
  const double r0 = piece.rate_from_radps;
  const double change = piece.rate_to_radps - r0;
  if (change == 0.0) return {piece.angle_at_start_rad + r0 * tau, r0, 0.0};
  const double x = tau / piece.duration_s;
  return {piece.angle_at_start_rad + piece.duration_s * (r0 * x + change * smooth::integral(x)),
          r0 + change * smooth::step(x), change * smooth::slope(x) / piece.duration_s};
}

RotaryTableKinematics::Motion RotaryTableKinematics::evaluate(double t_s) const {
  const auto after = std::upper_bound(timeline_.begin(), timeline_.end(), t_s,
                                      [](double t, const ProcedureSegment& s) { return t < s.end_s; });
  if (after == timeline_.end()) {
    return {orientation_attitude_.back(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  }
  const ProcedureSegment& segment = *after;
  const auto k = static_cast<std::size_t>(segment.orientation);
  const double tau = std::max(0.0, t_s - segment.start_s);
  switch (segment.kind) {
    case ProcedureSegmentKind::lead_in:
    case ProcedureSegmentKind::rest:
      break;
    case ProcedureSegmentKind::swing: {
      const Eigen::Vector3d table = swing_state(tau);
      const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(table.x(), Eigen::Vector3d::UnitZ())) *
                                   orientation_attitude_[k];
      return {q, up_in_b_[k] * table.y(), up_in_b_[k] * table.z()};
    }
    case ProcedureSegmentKind::reorient: {
      const double duration = segment.end_s - segment.start_s;
      const double x = std::clamp(tau / duration, 0.0, 1.0);
      const double angle = reorient_angle_rad_[k];
      const Eigen::Vector3d& axis = reorient_axis_b_[k];
      const Eigen::Quaterniond q =
          orientation_attitude_[k] * Eigen::Quaterniond(Eigen::AngleAxisd(angle * smooth::step(x), axis));
      return {q, axis * (angle * smooth::slope(x) / duration),
              axis * (angle * smooth::curvature(x) / (duration * duration))};
    }
  }
  return {orientation_attitude_[k], Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

Eigen::Quaterniond RotaryTableKinematics::attitude(double t_s) const { return evaluate(t_s).attitude; }
Eigen::Vector3d RotaryTableKinematics::body_rate(double t_s) const { return evaluate(t_s).rate; }
Eigen::Vector3d RotaryTableKinematics::body_accel(double t_s) const { return evaluate(t_s).accel; }

double RotaryTableKinematics::table_angle_rad(double t_s) const {
  const auto after = std::upper_bound(timeline_.begin(), timeline_.end(), t_s,
                                      [](double t, const ProcedureSegment& s) { return t < s.end_s; });
  if (after == timeline_.end() || after->kind != ProcedureSegmentKind::swing) return 0.0;
  return swing_state(std::max(0.0, t_s - after->start_s)).x();
}

}  // namespace driftless::sim
