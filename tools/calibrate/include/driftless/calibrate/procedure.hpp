#pragma once
// The calibration procedure as driftless-calibrate expects it (docs/calibration.md): the housing
// on a rotary table whose axis is vertical, in six orientations, at rest and then swung about the
// vertical at a known constant rate, while the unit runs its normal servo schedule.
#include <array>
#include <string>

#include <Eigen/Core>

namespace driftless::cal {

inline constexpr int kOrientationCount = 6;

// C_NB = Rz(yaw)·Ry(pitch)·Rx(roll) maps body to the local ENU frame N with the table at angle 0.
struct Orientation {
  const char* name;   // "+z up"
  const char* label;  // "+z", for lists
  double roll_deg;
  double pitch_deg;
  double yaw_deg;
};

// In the procedure's order.
const std::array<Orientation, kOrientationCount>& procedure_orientations();

Eigen::Matrix3d body_to_nav(int orientation);
// The body axis that points up in `orientation` (a unit vector along ±x, ±y or ±z).
Eigen::Vector3d up_in_body(int orientation);

// WGS-84 normal gravity at the surface (Somigliana), m/s².
double normal_gravity_mps2(double latitude_rad);
// Earth rotation in B for `orientation` with the table turned by table_angle_rad about the vertical.
Eigen::Vector3d earth_rate_in_body(int orientation, double latitude_rad, double table_angle_rad);

struct ProcedureSettings {
  double latitude_deg = 0.0;
  double table_rate_dps = 30.0;
  double window_s = 1.0;            // window means are taken over this much settled data
  double min_rest_s = 20.0;         // settled rest needed per orientation and sensor
  double min_segment_s = 15.0;      // an orientation held shorter than this is a reorientation
  double bias_knot_spacing_s = 30.0;
  double rate_tolerance = 0.1;      // measured swing rate may differ this much (fraction) from the table rate
  // Half-range of a servo move's landing error (a hobby servo: ±0.2°): only where the fit's
  // estimate of the landings' spread starts.
  double servo_repeatability_deg = 0.2;
};

}  // namespace driftless::cal
