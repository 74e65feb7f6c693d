#pragma once
// The physical world of the simulated unit: the housing's motion on the rotating Earth, two
// servos turning two IMUs, temperatures, and each IMU's error model. It integrates on a fixed
// time grid (so the truth never depends on how callers chop time) and answers the chip
// models' sample requests with the analogue sensor outputs at the requested instant.
#include <array>
#include <cstdint>
#include <deque>
#include <optional>

#include "driftless/hal/clock.hpp"
#include "driftless/sim_hal/fault_script.hpp"
#include "driftless/sim_hal/imu_signal_source.hpp"
#include "driftless/sim_hal/motion_profile.hpp"
#include "driftless/sim_hal/random.hpp"
#include "driftless/sim_hal/sensor_error_model.hpp"
#include "driftless/sim_hal/servo_model.hpp"
#include "driftless/sim_hal/truth.hpp"
#include "driftless/sim_hal/world_config.hpp"

namespace driftless::sim {

class World : public ImuSignalSource {
 public:
  // `seed` draws everything that differs from run to run: white noise, in-run bias walks, each
  // servo move's repeatability, gear chatter, airframe vibration. With `unit_seed` set, the
  // unit's fixed parameters (each sensor's turn-on errors incl. scale/misalignment and
  // g-sensitivity, each servo's end-point offsets) come from it instead, so two runs with one
  // unit seed are the same unit with different noise; unit_seed == seed gives the same world
  // as no unit seed. Throws std::invalid_argument for an unusable configuration.
  World(const WorldConfig& config, std::uint64_t seed, std::optional<std::uint64_t> unit_seed = std::nullopt);

  // Moves the world forward to `t` (any increment; a time in the past is ignored and counted).
  void advance_to(hal::TimeNs t);
  // The servo reacts at the first grid instant at or after `t` (a real servo reacts to a
  // pulse only after it has ended, so this latency is physical). 0 = no pulse: drive off.
  // Throws std::out_of_range for a servo index other than 0 or 1.
  void set_servo_pulse(int servo, hal::TimeNs t, double pulse_width_s);
  // servo_stall, servo_stop_short and bias_step take effect at `fault.at`; the chip-level
  // kinds are the chip models' business and are ignored here.
  void apply_fault(const Fault& fault);

  TruthSample truth() const;
  // The analogue output of sensor 0 or 1 at `t` (advances the world to `t` first). Throws
  // std::out_of_range for another index, std::invalid_argument for dt_s <= 0.
  ImuAnalog sample(int sensor, hal::TimeNs t, double dt_s) override;
  std::optional<ImuInput> true_input(int sensor) const override;

  hal::TimeNs now() const { return current_.t; }
  const WorldConfig& config() const { return config_; }
  const MotionProfile& motion() const { return motion_; }
  // The drawn fixed parameters of sensor 0 or 1 (C_g, C_a, G, turn-on bias, temperature terms).
  const SensorErrorParameters& error_parameters(int sensor) const;
  const ServoModel& servo(int servo) const;
  Eigen::Matrix3d sensor_to_body(int sensor) const;  // R_i(θ_i) now
  int backward_requests() const { return backward_requests_; }

 private:
  struct HousingMode {
    double angle = 0.0;
    double rate = 0.0;
    double accel = 0.0;
  };
  struct State {
    hal::TimeNs t = 0;
    std::int64_t step_index = 0;
    Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();
    Eigen::Vector3d velocity_n = Eigen::Vector3d::Zero();
    Eigen::Vector3d position_n = Eigen::Vector3d::Zero();
    std::array<ServoModel, 2> servos;
    std::array<double, 2> die_temp_c = {0.0, 0.0};
    std::array<InRunBias, 2> gyro_in_run;
    std::array<InRunBias, 2> accel_in_run;
    std::array<Rng, 2> in_run_rng = {Rng(0), Rng(0)};
    std::array<HousingMode, 2> modes;
    std::array<Rng, 2> coupling_rng = {Rng(0), Rng(0)};
  };
  struct PendingEvent {
    hal::TimeNs at = 0;
    int servo = 0;
    enum class Kind { pulse, stall, stop_short } kind = Kind::pulse;
    double value = 0.0;
  };
  struct Instant {
    TruthSample truth;
    std::array<Eigen::Matrix3d, 2> sensor_to_body;
  };

  void apply_due_events(State& state);
  void integrate(State& state, hal::TimeNs dt_ns) const;
  void step_housing_modes(State& state, double h_s) const;
  void step_grid();
  const Instant& instant() const;
  Instant compute_instant(const State& state) const;

  WorldConfig config_;
  MotionProfile motion_;
  double gravity_mps2_;
  hal::TimeNs step_ns_;
  std::int64_t bias_update_steps_;
  std::array<SensorErrorModel, 2> errors_;
  std::array<Rng, 2> noise_rng_;
  std::deque<PendingEvent> pending_;
  State grid_;     // committed state on the integration grid
  State current_;  // grid_ carried forward to the latest requested time
  mutable std::optional<Instant> instant_;
  int backward_requests_ = 0;
};

}  // namespace driftless::sim
