#include "driftless/sim_hal/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "driftless/sim_hal/earth.hpp"

namespace driftless::sim {
namespace {

constexpr hal::TimeNs kMaxStep_ns = 1'000'000;
constexpr hal::TimeNs kServoSubstep_ns = 125'000;
static_assert(static_cast<double>(kServoSubstep_ns) * 1e-9 <= ServoModel::kMaxSubstep_s);

void check_index(int index, const char* what) {
  if (index != 0 && index != 1) throw std::out_of_range(std::string(what) + " index must be 0 or 1");
}

void validate_config(WorldConfig& config) {
  if (!(config.step_s > 0.0) || config.step_s > 1e-3)
    throw std::invalid_argument("world config: step_s must be in (0, 1 ms]");
  if (!(config.bias_update_interval_s >= config.step_s))
    throw std::invalid_argument("world config: bias_update_interval_s must be >= step_s");
  if (!(std::abs(config.latitude_rad) <= std::numbers::pi / 2.0))
    throw std::invalid_argument("world config: latitude must be within +-90 deg");
  for (SensorMount& mount : config.mounts) {
    if (!(mount.axis_b.norm() > 1e-12)) throw std::invalid_argument("world config: servo axis must be non-zero");
    mount.axis_b.normalize();
    const double orthonormality = (mount.mounting.transpose() * mount.mounting - Eigen::Matrix3d::Identity()).norm();
    if (!(orthonormality < 1e-9) || !(mount.mounting.determinant() > 0.0))
      throw std::invalid_argument("world config: mounting must be a rotation matrix");
  }
  for (const DieThermalConfig& die : config.die)
    if (!(die.time_constant_s >= 0.0)) throw std::invalid_argument("world config: die time constant must be >= 0");
  const VibrationCouplingConfig& c = config.coupling;
  if (!(c.mode_frequency_hz > 0.0) || !(c.mode_damping_ratio > 0.0 && c.mode_damping_ratio < 1.0) ||
      !(c.chatter_radps2 >= 0.0))
    throw std::invalid_argument("world config: coupling needs frequency > 0, 0 < damping < 1, chatter >= 0");
  validate(config.temperature);
}

SensorErrorModel make_error_model(const SensorErrorSpec& spec, std::uint64_t seed, int sensor) {
  validate(spec);
  Rng rng(seed, rng_stream::turn_on_errors(sensor));
  return SensorErrorModel(spec, draw_error_parameters(spec, rng));
}

// The servo draws its two end-point offsets first from its stream, then one repeatability
// error per move. For a unit seed the offsets are drawn here as the servo itself would draw
// them and handed over as a spread-free nominal; the servo still consumes its two draws from
// the run's stream, so unit_seed == seed reproduces the single-seed servo bit for bit.
ServoModel make_servo(const ServoConfig& config, std::uint64_t seed, std::optional<std::uint64_t> unit_seed, int servo) {
  if (!unit_seed) return ServoModel(config, Rng(seed, rng_stream::servo(servo)));
  validate(config);
  Rng unit_rng(*unit_seed, rng_stream::servo(servo));
  ServoConfig unit = config;
  for (std::size_t end = 0; end < 2; ++end)
    unit.endpoint_offset_nominal_rad[end] = config.endpoint_offset_nominal_rad[end] +
                                            unit_rng.symmetric(config.endpoint_offset_spread_rad);
  unit.endpoint_offset_spread_rad = 0.0;
  return ServoModel(unit, Rng(seed, rng_stream::servo(servo)));
}

}  // namespace

World::World(const WorldConfig& config, std::uint64_t seed, std::optional<std::uint64_t> unit_seed)
    : config_(config),
      motion_(config.motion, earth::normal_gravity_mps2(config.latitude_rad, config.height_m), seed),
      gravity_mps2_(earth::normal_gravity_mps2(config.latitude_rad, config.height_m)),
      step_ns_(hal::from_seconds(config.step_s)),
      bias_update_steps_(1),
      errors_{make_error_model(config.sensors[0], unit_seed.value_or(seed), 0),
              make_error_model(config.sensors[1], unit_seed.value_or(seed), 1)},
      noise_rng_{Rng(seed, rng_stream::white_noise(0)), Rng(seed, rng_stream::white_noise(1))} {
  validate_config(config_);
  if (step_ns_ <= 0 || step_ns_ > kMaxStep_ns) throw std::invalid_argument("world config: step_s must be in (0, 1 ms]");
  bias_update_steps_ =
      std::max<std::int64_t>(1, std::llround(config_.bias_update_interval_s / hal::to_seconds(step_ns_)));

  grid_.q_nb = motion_.reference_attitude(0.0);
  grid_.velocity_n = motion_.reference_velocity_n(0.0);
  const double ambient = ambient_temperature_c(config_.temperature, 0.0);
  for (int i = 0; i < 2; ++i) {
    const auto index = static_cast<std::size_t>(i);
    grid_.servos[index] = make_servo(config_.servos[index], seed, unit_seed, i);
    grid_.die_temp_c[index] = ambient + config_.die[index].offset_c;
    grid_.in_run_rng[index] = Rng(seed, rng_stream::in_run_bias(i));
    grid_.gyro_in_run[index] = InRunBias(config_.sensors[index].gyro, grid_.in_run_rng[index]);
    grid_.accel_in_run[index] = InRunBias(config_.sensors[index].accel, grid_.in_run_rng[index]);
    grid_.coupling_rng[index] = Rng(seed, rng_stream::coupling(i));
  }
  current_ = grid_;
}

void World::set_servo_pulse(int servo, hal::TimeNs t, double pulse_width_s) {
  check_index(servo, "servo");
  if (!std::isfinite(pulse_width_s) || pulse_width_s < 0.0)
    throw std::invalid_argument("set_servo_pulse: pulse width must be finite and >= 0");
  PendingEvent event{t, servo, PendingEvent::Kind::pulse, pulse_width_s};
  // Keep the queue ordered by time; equal times stay in arrival order.
  const auto position = std::upper_bound(pending_.begin(), pending_.end(), event,
                                         [](const PendingEvent& a, const PendingEvent& b) { return a.at < b.at; });
  pending_.insert(position, event);
}

void World::apply_fault(const Fault& fault) {
  switch (fault.kind) {
    case FaultKind::servo_stall:
    case FaultKind::servo_stop_short: {
      check_index(fault.target, "fault target");
      const bool stall = fault.kind == FaultKind::servo_stall;
      PendingEvent event{fault.at, fault.target, stall ? PendingEvent::Kind::stall : PendingEvent::Kind::stop_short,
                         stall ? hal::to_seconds(fault.duration) : fault.magnitude};
      const auto position = std::upper_bound(pending_.begin(), pending_.end(), event,
                                             [](const PendingEvent& a, const PendingEvent& b) { return a.at < b.at; });
      pending_.insert(position, event);
      break;
    }
    case FaultKind::bias_step:
      check_index(fault.target, "fault target");
      errors_[static_cast<std::size_t>(fault.target)].add_bias_step({fault.at, fault.gyro_step_radps, fault.accel_step_mps2});
      instant_.reset();
      break;
    case FaultKind::i2c_nack:
    case FaultKind::sensor_reset:
    case FaultKind::stuck_data:
    case FaultKind::fifo_overflow:
    case FaultKind::bus_hang:
    case FaultKind::bus_low:
    case FaultKind::wrong_whoami:
    case FaultKind::register_corrupt:
    case FaultKind::pwm_gone:
    case FaultKind::drdy_missing:
    case FaultKind::drdy_spurious:
    case FaultKind::clock_jump:
      break;  // the chip models' faults, not the physics'
  }
}

void World::apply_due_events(State& state) {
  while (!pending_.empty() && pending_.front().at <= state.t) {
    const PendingEvent event = pending_.front();
    pending_.pop_front();
    ServoModel& servo = state.servos[static_cast<std::size_t>(event.servo)];
    switch (event.kind) {
      case PendingEvent::Kind::pulse:
        servo.command_pulse(event.value);
        break;
      case PendingEvent::Kind::stall:
        servo.stall(event.value);
        break;
      case PendingEvent::Kind::stop_short:
        servo.set_stop_short(event.value);
        break;
    }
  }
}

void World::step_housing_modes(State& state, double h_s) const {
  const VibrationCouplingConfig& c = config_.coupling;
  const double w = 2.0 * std::numbers::pi * c.mode_frequency_hz;
  const double zeta = c.mode_damping_ratio;
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  for (std::size_t j = 0; j < 2; ++j) {
    HousingMode& mode = state.modes[j];
    const ServoModel& servo = state.servos[j];
    const double chatter_level = std::abs(servo.rate_radps()) / servo.config().slew_rate_radps;
    double input = -c.reaction_ratio * servo.accel_radps2();
    if (chatter_level > 0.0 && c.chatter_radps2 > 0.0)
      input += c.chatter_radps2 * chatter_level * state.coupling_rng[j].normal();
    if (input == 0.0 && std::abs(mode.angle) < 1e-15 && std::abs(mode.rate) < 1e-13) {
      mode = HousingMode{};
      continue;
    }
    // Exact response of the damped mode to an input held over the substep.
    const double equilibrium = input / (w * w);
    const double y0 = mode.angle - equilibrium;
    const double v0 = mode.rate;
    const double decay = std::exp(-zeta * w * h_s);
    const double cosine = std::cos(wd * h_s);
    const double sine = std::sin(wd * h_s);
    mode.angle = equilibrium + decay * (y0 * cosine + (v0 + zeta * w * y0) / wd * sine);
    mode.rate = decay * (v0 * cosine - (w * w * y0 + zeta * w * v0) / wd * sine);
    mode.accel = input - 2.0 * zeta * w * mode.rate - w * w * mode.angle;
  }
}

void World::integrate(State& state, hal::TimeNs dt_ns) const {
  if (dt_ns <= 0) return;
  const double t0 = hal::to_seconds(state.t);
  const double dt = hal::to_seconds(dt_ns);
  const double t_mid = t0 + 0.5 * dt;

  const BodyKinematics mid = motion_.at(t_mid);
  const double angle = mid.omega_nb_b.norm() * dt;
  if (angle > 0.0) state.q_nb = state.q_nb * Eigen::Quaterniond(Eigen::AngleAxisd(angle, mid.omega_nb_b.normalized()));
  state.q_nb.normalize();
  const Eigen::Vector3d velocity_before = state.velocity_n;
  state.velocity_n += mid.accel_n * dt;
  state.position_n += 0.5 * (velocity_before + state.velocity_n) * dt;

  const double ambient_mid = ambient_temperature_c(config_.temperature, t_mid);
  const double ambient_end = ambient_temperature_c(config_.temperature, t0 + dt);
  for (std::size_t i = 0; i < 2; ++i)
    state.die_temp_c[i] = step_die_temperature(config_.die[i], state.die_temp_c[i], ambient_mid, ambient_end, dt);

  const bool coupling = config_.effects.vibration_coupling;
  const bool quiet = state.servos[0].at_rest() && state.servos[1].at_rest() &&
                     (!coupling || (state.modes[0].angle == 0.0 && state.modes[0].rate == 0.0 &&
                                    state.modes[1].angle == 0.0 && state.modes[1].rate == 0.0));
  if (!quiet) {
    const hal::TimeNs substeps = (dt_ns + kServoSubstep_ns - 1) / kServoSubstep_ns;
    const double h = dt / static_cast<double>(substeps);
    for (hal::TimeNs k = 0; k < substeps; ++k) {
      for (ServoModel& servo : state.servos) servo.step(h);
      if (coupling) step_housing_modes(state, h);
    }
  } else {
    for (ServoModel& servo : state.servos) servo.step(dt);
  }
  state.t += dt_ns;
}

void World::step_grid() {
  apply_due_events(grid_);
  integrate(grid_, step_ns_);
  ++grid_.step_index;
  if (grid_.step_index % bias_update_steps_ == 0) {
    const double interval = hal::to_seconds(step_ns_) * static_cast<double>(bias_update_steps_);
    for (std::size_t i = 0; i < 2; ++i) {
      grid_.gyro_in_run[i].step(interval, grid_.in_run_rng[i]);
      grid_.accel_in_run[i].step(interval, grid_.in_run_rng[i]);
    }
  }
}

void World::advance_to(hal::TimeNs t) {
  if (t < current_.t) {
    ++backward_requests_;
    return;
  }
  if (t == current_.t) return;
  while (grid_.t + step_ns_ <= t) step_grid();
  apply_due_events(grid_);
  current_ = grid_;
  integrate(current_, t - grid_.t);
  instant_.reset();
}

const World::Instant& World::instant() const {
  if (!instant_) instant_ = compute_instant(current_);
  return *instant_;
}

World::Instant World::compute_instant(const State& state) const {
  const EffectSwitches& on = config_.effects;
  const double t_s = hal::to_seconds(state.t);
  const BodyKinematics kin = motion_.at(t_s);
  const Eigen::Matrix3d c_bn = state.q_nb.toRotationMatrix().transpose();
  const Eigen::Vector3d earth_rate_n =
      on.earth_rate ? earth::earth_rate_n(config_.latitude_rad) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d earth_rate_b = c_bn * earth_rate_n;
  const Eigen::Vector3d omega_b = kin.omega_nb_b + earth_rate_b;
  const Eigen::Vector3d alpha_b = kin.alpha_nb_b - kin.omega_nb_b.cross(earth_rate_b);
  Eigen::Vector3d specific_force_n = kin.accel_n - earth::gravity_n(config_.latitude_rad, config_.height_m);
  if (on.coriolis) specific_force_n += 2.0 * earth::earth_rate_n(config_.latitude_rad).cross(state.velocity_n);
  const Eigen::Vector3d specific_force_b = c_bn * specific_force_n + kin.vibration_accel_b;

  Instant out;
  TruthSample& truth = out.truth;
  truth.t_s = t_s;
  truth.omega_b_radps = omega_b;
  truth.specific_force_b_mps2 = specific_force_b;
  truth.vibration_rate_b_radps = kin.vibration_rate_b;
  truth.vibration_force_b_mps2 = kin.vibration_accel_b;
  truth.q_nb = state.q_nb;
  truth.velocity_n_mps = state.velocity_n;
  truth.position_n_m = state.position_n;
  truth.ambient_temp_c = ambient_temperature_c(config_.temperature, t_s);

  std::array<Eigen::Vector3d, 2> position_b;
  for (std::size_t i = 0; i < 2; ++i) {
    const SensorMount& mount = config_.mounts[i];
    const ServoModel& servo = state.servos[i];
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(servo.angle_rad(), mount.axis_b).toRotationMatrix();
    out.sensor_to_body[i] = turn * mount.mounting;
    position_b[i] = mount.pivot_b + turn * mount.lever_arm_b;
    truth.theta_rad[i] = servo.angle_rad();
    truth.theta_rate_radps[i] = servo.rate_radps();
    truth.theta_accel_radps2[i] = servo.accel_radps2();
    truth.theta_mean_landing_rad[i] = servo.settle_angle_rad() - servo.last_repeatability_error_rad();
    truth.temp_c[i] = state.die_temp_c[i];
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const SensorMount& mount = config_.mounts[i];
    const double rate = truth.theta_rate_radps[i];
    const double accel = truth.theta_accel_radps2[i];
    Eigen::Vector3d gyro_b = omega_b;
    if (on.servo_rate_in_gyro) gyro_b += rate * mount.axis_b;
    Eigen::Vector3d force_b = specific_force_b;
    Eigen::Vector3d vibration_force_b = kin.vibration_accel_b;
    if (on.lever_arm) {
      const Eigen::Vector3d& p = position_b[i];
      const Eigen::Vector3d radius = p - mount.pivot_b;
      const Eigen::Vector3d tangential = mount.axis_b.cross(radius);
      const Eigen::Vector3d p_dot = rate * tangential;
      const Eigen::Vector3d p_ddot = accel * tangential + rate * rate * mount.axis_b.cross(tangential);
      const auto lever = [&](const Eigen::Vector3d& w, const Eigen::Vector3d& a) -> Eigen::Vector3d {
        return a.cross(p) + w.cross(w.cross(p)) + 2.0 * w.cross(p_dot);
      };
      force_b += alpha_b.cross(p) + omega_b.cross(omega_b.cross(p)) + 2.0 * omega_b.cross(p_dot) + p_ddot;
      // The vibration's part of the lever-arm terms: all of them less those of the motion without
      // it (nothing to compute for a unit without airframe vibration).
      if (!kin.vibration_rate_b.isZero(0.0) || !kin.vibration_alpha_b.isZero(0.0)) {
        const Eigen::Vector3d smooth_omega_b = omega_b - kin.vibration_rate_b;
        const Eigen::Vector3d smooth_alpha_b = alpha_b - kin.vibration_alpha_b + kin.vibration_rate_b.cross(earth_rate_b);
        vibration_force_b += lever(omega_b, alpha_b) - lever(smooth_omega_b, smooth_alpha_b);
      }
    }
    if (on.vibration_coupling) {
      const std::size_t j = 1 - i;
      const Eigen::Vector3d& rocking_axis = config_.mounts[j].axis_b;
      gyro_b += state.modes[j].rate * rocking_axis;
      force_b += state.modes[j].accel * rocking_axis.cross(position_b[i]);
    }
    const Eigen::Matrix3d body_to_sensor = out.sensor_to_body[i].transpose();
    truth.omega_s_radps[i] = body_to_sensor * gyro_b;
    truth.specific_force_s_mps2[i] = body_to_sensor * force_b;
    truth.vibration_rate_s_radps[i] = body_to_sensor * kin.vibration_rate_b;
    truth.vibration_force_s_mps2[i] = body_to_sensor * vibration_force_b;
    if (on.sensor_errors) {
      const SensorErrorModel& model = errors_[i];
      truth.gyro_bias_radps[i] = model.gyro_bias(state.gyro_in_run[i].value(), state.die_temp_c[i],
                                                 truth.specific_force_s_mps2[i], state.t);
      truth.accel_bias_mps2[i] = model.accel_bias(state.accel_in_run[i].value(), state.die_temp_c[i], state.t);
    }
  }
  return out;
}

TruthSample World::truth() const { return instant().truth; }

ImuAnalog World::sample(int sensor, hal::TimeNs t, double dt_s) {
  check_index(sensor, "sensor");
  if (!(dt_s > 0.0)) throw std::invalid_argument("sample: dt_s must be > 0");
  if (t > current_.t) advance_to(t);
  if (t < current_.t) ++backward_requests_;
  const auto i = static_cast<std::size_t>(sensor);
  const TruthSample& truth = instant().truth;
  ImuAnalog out{truth.omega_s_radps[i], truth.specific_force_s_mps2[i], truth.temp_c[i]};
  if (config_.effects.sensor_errors) {
    const SensorErrorModel& model = errors_[i];
    const SensorErrorParameters& p = model.parameters();
    out.gyro_radps = p.gyro.scale_misalignment * truth.omega_s_radps[i] + truth.gyro_bias_radps[i] +
                     model.gyro_noise(dt_s, noise_rng_[i]);
    out.accel_mps2 = p.accel.scale_misalignment * truth.specific_force_s_mps2[i] + truth.accel_bias_mps2[i] +
                     model.accel_noise(dt_s, noise_rng_[i]);
  }
  return out;
}

std::optional<ImuInput> World::true_input(int sensor) const {
  check_index(sensor, "sensor");
  const auto i = static_cast<std::size_t>(sensor);
  const TruthSample& truth = instant().truth;
  return ImuInput{truth.omega_s_radps[i], truth.specific_force_s_mps2[i]};
}

const SensorErrorParameters& World::error_parameters(int sensor) const {
  check_index(sensor, "sensor");
  return errors_[static_cast<std::size_t>(sensor)].parameters();
}

const ServoModel& World::servo(int servo) const {
  check_index(servo, "servo");
  return current_.servos[static_cast<std::size_t>(servo)];
}

Eigen::Matrix3d World::sensor_to_body(int sensor) const {
  check_index(sensor, "sensor");
  return instant().sensor_to_body[static_cast<std::size_t>(sensor)];
}

}  // namespace driftless::sim
