#include "driftless/sim_hal/motion_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "driftless/sim_hal/random.hpp"
#include "smoothstep.hpp"

namespace driftless::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Step of the central differences that turn the analytic Euler angles into body rates;
// small enough for a truncation error far below 1e-9 rad/s, large enough for round-off.
constexpr double kDifferenceStep_s = 1e-4;


Eigen::Vector3d euler_rates_to_body_rate(const Eigen::Vector3d& euler, const Eigen::Vector3d& euler_rate) {
  const double sr = std::sin(euler.x());
  const double cr = std::cos(euler.x());
  const double sp = std::sin(euler.y());
  const double cp = std::cos(euler.y());
  return {euler_rate.x() - euler_rate.z() * sp, euler_rate.y() * cr + euler_rate.z() * sr * cp,
          -euler_rate.y() * sr + euler_rate.z() * cr * cp};
}

void validate_flight(const FlightMotion& flight) {
  if (flight.legs.empty()) throw std::invalid_argument("flight profile: needs at least one leg");
  if (!(flight.transition_s > 0.0)) throw std::invalid_argument("flight profile: transition_s must be > 0");
  if (!(flight.speed_mps >= 0.0)) throw std::invalid_argument("flight profile: speed_mps must be >= 0");
  for (const FlightLeg& leg : flight.legs) {
    if (!(leg.duration_s >= flight.transition_s))
      throw std::invalid_argument("flight profile: every leg must last at least transition_s");
    if (!(std::abs(leg.climb_angle_rad) < 80.0 * kDeg))
      throw std::invalid_argument("flight profile: climb angle must be within +-80 deg");
  }
  const BodyVibrationConfig& vib = flight.vibration;
  if (vib.accel_rms_mps2 < 0.0 || vib.rate_rms_radps < 0.0 || !(vib.low_hz > 0.0) || vib.high_hz < vib.low_hz ||
      vib.components < 1)
    throw std::invalid_argument("flight profile: vibration needs rms >= 0, 0 < low_hz <= high_hz, components >= 1");
}

}  // namespace

std::vector<FlightLeg> default_flight_legs() {
  return {
      {20.0, 0.0, 0.0},             // straight and level
      {30.0, 3.0 * kDeg, 0.0},      // standard-rate turn left, 90°
      {20.0, 0.0, 5.0 * kDeg},      // climb
      {30.0, -3.0 * kDeg, 0.0},     // turn right, 90°
      {20.0, 0.0, -5.0 * kDeg},     // descent
      {15.0, 6.0 * kDeg, 3.0 * kDeg},  // steep climbing turn left, 90°
      {15.0, -6.0 * kDeg, -3.0 * kDeg},  // descending turn right back onto the first heading
  };
}

Eigen::Quaterniond attitude_from_euler(double roll_rad, double pitch_rad, double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()));
}

MotionProfile::MotionProfile(const MotionProfileConfig& config, double gravity_mps2, std::uint64_t seed)
    : config_(config), gravity_mps2_(gravity_mps2) {
  if (const auto* stationary = std::get_if<StationaryMotion>(&config_)) {
    initial_attitude_ = attitude_from_euler(stationary->roll_rad, stationary->pitch_rad, stationary->yaw_rad);
  } else if (const auto* table = std::get_if<TurntableMotion>(&config_)) {
    if (!(table->axis_b.norm() > 1e-12)) throw std::invalid_argument("turntable: axis_b must be non-zero");
    turntable_axis_b_ = table->axis_b.normalized();
    initial_attitude_ = attitude_from_euler(table->roll_rad, table->pitch_rad, table->yaw_rad);
  } else if (const auto* rig = std::get_if<RotaryTableMotion>(&config_)) {
    rotary_table_ = std::make_shared<const RotaryTableKinematics>(rig->procedure);
    initial_attitude_ = rotary_table_->attitude(0.0);
  } else {
    const auto& flight = std::get<FlightMotion>(config_);
    validate_flight(flight);
    double start = 0.0;
    for (std::size_t k = 0; k < flight.legs.size(); ++k) {
      const FlightLeg& leg = flight.legs[k];
      const FlightLeg& previous = flight.legs[k == 0 ? flight.legs.size() - 1 : k - 1];
      leg_start_s_.push_back(start);
      // Leg changes follow the quintic smoothstep, so the body rate (which needs the second
    // derivative of heading) has no jumps. Over the transition the mean of the quintic ramp is the mean of its end values.
      leg_heading_gain_.push_back(flight.transition_s * 0.5 * (previous.turn_rate_radps + leg.turn_rate_radps) +
                                  (leg.duration_s - flight.transition_s) * leg.turn_rate_radps);
      start += leg.duration_s;
    }
    cycle_s_ = start;
    first_leg_heading_gain_cycle0_ = flight.legs[0].duration_s * flight.legs[0].turn_rate_radps;
    for (double gain : leg_heading_gain_) cycle_heading_gain_ += gain;
    initial_attitude_ = reference_attitude(0.0);

    const BodyVibrationConfig& vib = flight.vibration;
    Rng rng(seed, rng_stream::body_vibration);
    const double per_component = std::sqrt(2.0 / vib.components);
    for (int k = 0; k < vib.components; ++k) {
      const double fraction = vib.components > 1 ? static_cast<double>(k) / (vib.components - 1) : 0.0;
      VibrationComponent c{};
      c.frequency_hz = vib.low_hz * std::pow(vib.high_hz / vib.low_hz, fraction);
      c.rate_phase_rad = rng.uniform(0.0, 2.0 * std::numbers::pi);
      c.accel_phase_rad = rng.uniform(0.0, 2.0 * std::numbers::pi);
      const Eigen::Vector3d rate_dir = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
      const Eigen::Vector3d accel_dir = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
      c.rate_amplitude_b = vib.rate_rms_radps * per_component * rate_dir;
      c.accel_amplitude_b = vib.accel_rms_mps2 * per_component * accel_dir;
      vibration_.push_back(c);
    }
  }
}

MotionProfile::FlightState MotionProfile::flight_state(double t_s) const {
  const auto& flight = std::get<FlightMotion>(config_);
  const double t = std::max(t_s, -1.0);  // negative times only come from the central differences
  const double cycle_count = t > 0.0 ? std::floor(t / cycle_s_) : 0.0;
  const bool first_cycle = cycle_count < 0.5;
  const double in_cycle = t - cycle_count * cycle_s_;
  std::size_t k = 0;
  while (k + 1 < leg_start_s_.size() && in_cycle >= leg_start_s_[k + 1]) ++k;

  double heading = flight.initial_heading_rad;
  if (!first_cycle) heading += first_leg_heading_gain_cycle0_ - leg_heading_gain_[0] + cycle_count * cycle_heading_gain_;
  for (std::size_t j = 0; j < k; ++j)
    heading += (j == 0 && first_cycle) ? first_leg_heading_gain_cycle0_ : leg_heading_gain_[j];

  const FlightLeg& leg = flight.legs[k];
  const FlightLeg& previous =
      (k == 0) ? (first_cycle ? flight.legs[0] : flight.legs.back()) : flight.legs[k - 1];
  const double transition = flight.transition_s;
  const double tau = in_cycle - leg_start_s_[k];
  const double turn_change = leg.turn_rate_radps - previous.turn_rate_radps;
  const double climb_change = leg.climb_angle_rad - previous.climb_angle_rad;

  FlightState state{};
  if (tau < 0.0) {
    state = {heading + previous.turn_rate_radps * tau, previous.turn_rate_radps, previous.climb_angle_rad, 0.0};
  } else if (tau < transition) {
    const double x = tau / transition;
    state.heading_rad = heading + previous.turn_rate_radps * tau + turn_change * transition * smooth::integral(x);
    state.heading_rate_radps = previous.turn_rate_radps + turn_change * smooth::step(x);
    state.climb_rad = previous.climb_angle_rad + climb_change * smooth::step(x);
    state.climb_rate_radps = climb_change * smooth::slope(x) / transition;
  } else {
    state.heading_rad = heading + transition * 0.5 * (previous.turn_rate_radps + leg.turn_rate_radps) +
                        leg.turn_rate_radps * (tau - transition);
    state.heading_rate_radps = leg.turn_rate_radps;
    state.climb_rad = leg.climb_angle_rad;
    state.climb_rate_radps = 0.0;
  }
  return state;
}

Eigen::Vector3d MotionProfile::flight_accel_n(double t_s) const {
  const double speed = std::get<FlightMotion>(config_).speed_mps;
  const FlightState s = flight_state(t_s);
  const double sg = std::sin(s.climb_rad);
  const double cg = std::cos(s.climb_rad);
  const double sh = std::sin(s.heading_rad);
  const double ch = std::cos(s.heading_rad);
  return speed * (s.climb_rate_radps * Eigen::Vector3d(-sg * ch, -sg * sh, cg) +
                  s.heading_rate_radps * Eigen::Vector3d(-cg * sh, cg * ch, 0.0));
}

Eigen::Vector3d MotionProfile::flight_euler(double t_s) const {
  const FlightState s = flight_state(t_s);
  const double pitch = -s.climb_rad;  // x_B = (cosθ cosψ, cosθ sinψ, −sinθ) must follow the velocity
  const Eigen::Vector3d specific_force_n = flight_accel_n(t_s) + Eigen::Vector3d(0.0, 0.0, gravity_mps2_);
  // Bank so that the specific force lies in the x_B–z_B plane: no sideslip, coordinated turn.
  const Eigen::Vector3d y_unbanked(-std::sin(s.heading_rad), std::cos(s.heading_rad), 0.0);
  const Eigen::Vector3d z_unbanked(std::sin(pitch) * std::cos(s.heading_rad), std::sin(pitch) * std::sin(s.heading_rad),
                                   std::cos(pitch));
  const double roll = std::atan2(-specific_force_n.dot(y_unbanked), specific_force_n.dot(z_unbanked));
  return {roll, pitch, s.heading_rad};
}

Eigen::Vector3d MotionProfile::flight_body_rate(double t_s) const {
  const Eigen::Vector3d euler_rate =
      (flight_euler(t_s + kDifferenceStep_s) - flight_euler(t_s - kDifferenceStep_s)) / (2.0 * kDifferenceStep_s);
  return euler_rates_to_body_rate(flight_euler(t_s), euler_rate);
}

BodyKinematics MotionProfile::at(double t_s) const {
  BodyKinematics k;
  if (std::holds_alternative<StationaryMotion>(config_)) return k;
  if (const auto* table = std::get_if<TurntableMotion>(&config_)) {
    k.omega_nb_b = table->rate_radps * turntable_axis_b_;
    return k;
  }
  if (rotary_table_) {
    k.omega_nb_b = rotary_table_->body_rate(t_s);
    k.alpha_nb_b = rotary_table_->body_accel(t_s);
    return k;
  }
  k.omega_nb_b = flight_body_rate(t_s);
  k.alpha_nb_b =
      (flight_body_rate(t_s + kDifferenceStep_s) - flight_body_rate(t_s - kDifferenceStep_s)) / (2.0 * kDifferenceStep_s);
  k.accel_n = flight_accel_n(t_s);
  for (const VibrationComponent& c : vibration_) {
    const double w = 2.0 * std::numbers::pi * c.frequency_hz;
    const Eigen::Vector3d rate = c.rate_amplitude_b * std::cos(w * t_s + c.rate_phase_rad);
    k.omega_nb_b += rate;
    k.vibration_rate_b += rate;
    const Eigen::Vector3d alpha = c.rate_amplitude_b * (w * std::sin(w * t_s + c.rate_phase_rad));
    k.alpha_nb_b -= alpha;
    k.vibration_alpha_b -= alpha;
    k.vibration_accel_b += c.accel_amplitude_b * std::sin(w * t_s + c.accel_phase_rad);
  }
  return k;
}

Eigen::Quaterniond MotionProfile::reference_attitude(double t_s) const {
  if (std::holds_alternative<StationaryMotion>(config_)) return initial_attitude_;
  if (const auto* table = std::get_if<TurntableMotion>(&config_))
    return initial_attitude_ * Eigen::Quaterniond(Eigen::AngleAxisd(table->rate_radps * t_s, turntable_axis_b_));
  if (rotary_table_) return rotary_table_->attitude(t_s);
  const Eigen::Vector3d e = flight_euler(t_s);
  return attitude_from_euler(e.x(), e.y(), e.z());
}

Eigen::Vector3d MotionProfile::reference_velocity_n(double t_s) const {
  const auto* flight = std::get_if<FlightMotion>(&config_);
  if (flight == nullptr) return Eigen::Vector3d::Zero();
  const FlightState s = flight_state(t_s);
  return flight->speed_mps * Eigen::Vector3d(std::cos(s.climb_rad) * std::cos(s.heading_rad),
                                             std::cos(s.climb_rad) * std::sin(s.heading_rad), std::sin(s.climb_rad));
}

}  // namespace driftless::sim
