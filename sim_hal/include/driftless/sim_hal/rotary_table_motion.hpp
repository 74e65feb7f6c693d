#pragma once
// The calibration rig: a rotary table with a vertical axis (local up, z_N) carrying the
// housing B in six orientations. In each one the table rests (accelerometers, g-sensitivity),
// then swings at a known constant rate between ±amplitude (gyro scale), then the unit is
// turned smoothly to the next orientation. The numbers live in one struct so the simulation,
// the tests, the benchmark and docs/sim.md ("Calibration rig") describe the same procedure.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace driftless::sim {

// Attitude of B on the table at table angle 0: C_NB = Rz(yaw)·Ry(pitch)·Rx(roll).
struct TableOrientation {
  std::string name;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  // This orientation's rest, when it differs from RotaryTableProcedure::rest_s.
  std::optional<double> rest_s;
};

// "+z up", "-z up", "+x up", "-x up", "+y up", "-y up", in that order; the first two rest 600 s.
std::vector<TableOrientation> default_table_orientations();

struct RotaryTableProcedure {
  std::vector<TableOrientation> orientations = default_table_orientations();
  double lead_in_s = 5.0;   // at rest in the first orientation before its rest segment
  // Where an orientation does not say otherwise: ~9 cycles of the 22.4 s servo schedule. 50 s
  // (2 cycles) left the fit's G errors as the lab's largest gyro term (docs/results.md, "A
  // longer rest on the rig").
  double rest_s = 200.0;
  double swing_rate_radps = 0.52359877559829887;      // 30 °/s, |table rate| while swinging
  double swing_amplitude_rad = 1.5707963267948966;    // 90°: the turning points are ±amplitude
  // Legs of the swing: 0 → +A → −A → … → 0; with 5 legs the table turns 90, 180, 180, 180, 90°.
  int swing_legs = 5;
  // Time to reverse from +rate to −rate (quintic smoothstep of the rate, so the angular
  // acceleration is continuous); starting from and stopping to rest take half of it.
  double turnaround_s = 0.3;
  double reorient_s = 10.0;  // smooth rotation from one orientation to the next
};

// How long the table rests in orientation k.
double rest_duration_s(const RotaryTableProcedure& procedure, int orientation);

// Throws std::invalid_argument for an unusable procedure (no orientations, non-positive rate,
// amplitude, turnaround or reorient time, fewer than 2 legs, turnarounds too long for the legs).
void validate(const RotaryTableProcedure& procedure);

enum class ProcedureSegmentKind {
  lead_in,   // at rest, orientation 0, table angle 0
  rest,      // at rest in `orientation`
  swing,     // table swinging in `orientation`
  reorient,  // turning from `orientation` to `orientation + 1`
};

struct ProcedureSegment {
  ProcedureSegmentKind kind = ProcedureSegmentKind::rest;
  int orientation = 0;  // index into RotaryTableProcedure::orientations
  double start_s = 0.0;
  double end_s = 0.0;
};

// A window inside a swing where the table turns at exactly ±swing_rate_radps.
struct ConstantRateWindow {
  int orientation = 0;
  double start_s = 0.0;
  double end_s = 0.0;
  double table_rate_radps = 0.0;  // signed, + = counter-clockwise seen from above
};

// One piece of a swing's rate profile, times from the swing's start: the table rate goes from
// `rate_from` to `rate_to` along a quintic smoothstep over `duration_s` (a hold when equal).
struct SwingRatePiece {
  double start_s = 0.0;
  double duration_s = 0.0;
  double rate_from_radps = 0.0;
  double rate_to_radps = 0.0;
  double angle_at_start_rad = 0.0;
};

// Segments in time order, contiguous from 0 to procedure_duration_s(); after the last
// segment the table stays at rest in the last orientation.
std::vector<ProcedureSegment> procedure_timeline(const RotaryTableProcedure& procedure);
std::vector<ConstantRateWindow> constant_rate_windows(const RotaryTableProcedure& procedure);
std::vector<SwingRatePiece> swing_rate_profile(const RotaryTableProcedure& procedure);
double procedure_duration_s(const RotaryTableProcedure& procedure);
double swing_duration_s(const RotaryTableProcedure& procedure);
const char* to_string(ProcedureSegmentKind kind);

// The analytic motion of B on the rig: attitude, body rate and its derivative (the table
// centre is B's origin and does not move).
class RotaryTableKinematics {
 public:
  explicit RotaryTableKinematics(const RotaryTableProcedure& procedure);

  Eigen::Quaterniond attitude(double t_s) const;   // C_NB
  Eigen::Vector3d body_rate(double t_s) const;     // ω_NB in B
  Eigen::Vector3d body_accel(double t_s) const;    // dω_NB/dt in B
  double table_angle_rad(double t_s) const;        // 0 outside the swings
  const RotaryTableProcedure& procedure() const { return procedure_; }
  const std::vector<ProcedureSegment>& timeline() const { return timeline_; }

 private:
  struct Motion {
    Eigen::Quaterniond attitude;
    Eigen::Vector3d rate;
    Eigen::Vector3d accel;
  };

  Motion evaluate(double t_s) const;
  // Table angle, rate and acceleration at `tau_s` after the swing's start.
  Eigen::Vector3d swing_state(double tau_s) const;

  RotaryTableProcedure procedure_;
  std::vector<ProcedureSegment> timeline_;
  std::vector<SwingRatePiece> swing_pieces_;
  std::vector<Eigen::Quaterniond> orientation_attitude_;
  std::vector<Eigen::Vector3d> up_in_b_;  // z_N expressed in B, per orientation
  std::vector<Eigen::Vector3d> reorient_axis_b_;
  std::vector<double> reorient_angle_rad_;
};

}  // namespace driftless::sim
