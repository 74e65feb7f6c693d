#pragma once
// How the housing B moves relative to the Earth-fixed local frame N = ENU (x east, y north,
// z up). Attitude is C_NB = Rz(yaw)·Ry(pitch)·Rx(roll): at zero angles x_B points east,
// y_B north, z_B up, so a unit lying level reads f = (0, 0, +g). Each profile is analytic in
// time; the world integrates the rates and accelerations it returns, and the profile's own
// reference attitude and velocity let tests check that integration.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "driftless/sim_hal/rotary_table_motion.hpp"

namespace driftless::sim {

struct StationaryMotion {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// A rate table turning B at a constant rate about an axis fixed in B (and so in N).
struct TurntableMotion {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitZ();
  double rate_radps = 0.17453292519943295;  // 10 °/s
};

// One leg of a flight: the turn rate (heading rate, + = counter-clockwise seen from above)
// and flight-path angle (+ = climbing) held after a smooth transition from the previous leg.
struct FlightLeg {
  double duration_s = 20.0;
  double turn_rate_radps = 0.0;
  double climb_angle_rad = 0.0;
};

// Broadband vibration: `components` sinusoids log-spaced over [low_hz, high_hz] with seeded
// phases and directions, scaled to the given RMS magnitudes.
struct BodyVibrationConfig {
  double accel_rms_mps2 = 0.3;
  double rate_rms_radps = 0.0087266462599716477;  // 0.5 °/s
  double low_hz = 20.0;
  double high_hz = 200.0;
  int components = 16;
};

std::vector<FlightLeg> default_flight_legs();

// Coordinated flight at constant airspeed: the nose follows the velocity (no sideslip, no
// angle of attack) and the bank angle makes the lateral specific force vanish.
struct FlightMotion {
  double initial_heading_rad = 0.0;  // yaw: 0 = flying east
  double speed_mps = 40.0;
  double transition_s = 3.0;  // smooth (C2) change of turn rate and climb angle between legs
  std::vector<FlightLeg> legs = default_flight_legs();  // repeated cyclically
  BodyVibrationConfig vibration;
};

// The calibration rig (rotary_table_motion.hpp): six orientations, rest, swings, reorientation.
struct RotaryTableMotion {
  RotaryTableProcedure procedure;
};

using MotionProfileConfig = std::variant<StationaryMotion, TurntableMotion, FlightMotion, RotaryTableMotion>;

struct BodyKinematics {
  Eigen::Vector3d omega_nb_b = Eigen::Vector3d::Zero();  // rate of B relative to N, in B
  Eigen::Vector3d alpha_nb_b = Eigen::Vector3d::Zero();  // its derivative, in B
  Eigen::Vector3d accel_n = Eigen::Vector3d::Zero();     // acceleration of B's origin relative to N
  // Linear vibration of the housing: micrometre displacements, so it enters the specific
  // force but not the trajectory.
  Eigen::Vector3d vibration_accel_b = Eigen::Vector3d::Zero();
  // The airframe vibration's part of omega_nb_b and alpha_nb_b.
  Eigen::Vector3d vibration_rate_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d vibration_alpha_b = Eigen::Vector3d::Zero();
};

Eigen::Quaterniond attitude_from_euler(double roll_rad, double pitch_rad, double yaw_rad);

class MotionProfile {
 public:
  // Throws std::invalid_argument for an unusable configuration (zero axis, legs shorter than
  // the transition, negative speed, ...). `gravity_mps2` sets the coordinated-turn bank.
  MotionProfile(const MotionProfileConfig& config, double gravity_mps2, std::uint64_t seed);

  BodyKinematics at(double t_s) const;
  // The analytic attitude and velocity, vibration excluded.
  Eigen::Quaterniond reference_attitude(double t_s) const;
  Eigen::Vector3d reference_velocity_n(double t_s) const;

 private:
  struct VibrationComponent {
    double frequency_hz;
    double rate_phase_rad;
    double accel_phase_rad;
    Eigen::Vector3d rate_amplitude_b;
    Eigen::Vector3d accel_amplitude_b;
  };
  struct FlightState {
    double heading_rad, heading_rate_radps, climb_rad, climb_rate_radps;
  };

  FlightState flight_state(double t_s) const;
  Eigen::Vector3d flight_euler(double t_s) const;  // roll, pitch, yaw
  Eigen::Vector3d flight_body_rate(double t_s) const;
  Eigen::Vector3d flight_accel_n(double t_s) const;

  MotionProfileConfig config_;
  double gravity_mps2_;
  std::shared_ptr<const RotaryTableKinematics> rotary_table_;  // shared: profiles are copied
  Eigen::Quaterniond initial_attitude_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d turntable_axis_b_ = Eigen::Vector3d::UnitZ();
  std::vector<double> leg_start_s_;       // within one cycle
  std::vector<double> leg_heading_gain_;  // heading change over each full leg (cycles after the first)
  double first_leg_heading_gain_cycle0_ = 0.0;
  double cycle_s_ = 0.0;
  double cycle_heading_gain_ = 0.0;
  std::vector<VibrationComponent> vibration_;
};

}  // namespace driftless::sim
