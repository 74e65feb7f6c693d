#include "driftless/sim_hal/scenarios.hpp"

#include <array>
#include <numbers>

namespace driftless::sim {
namespace {

constexpr std::array<std::string_view, 6> kScenarioNames{"lab",   "thermal",   "flight",
                                                        "shock", "turntable", "calibration-rig"};
constexpr std::array<std::string_view, 4> kPresetNames{"datasheet", "real_part", "ideal", "perfect"};
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kGravity = 9.80665;

}  // namespace

std::span<const std::string_view> scenario_names() { return kScenarioNames; }
std::span<const std::string_view> preset_names() { return kPresetNames; }

std::optional<UnitPreset> preset_by_name(std::string_view name) {
  if (name == "datasheet") return UnitPreset::datasheet;
  if (name == "real_part") return UnitPreset::real_part;
  if (name == "ideal") return UnitPreset::ideal;
  if (name == "perfect") return UnitPreset::perfect;
  return std::nullopt;
}

Fault shock_fault(hal::TimeNs at, int sensor) {
  Fault shock;
  shock.at = at;
  shock.kind = FaultKind::bias_step;
  shock.target = sensor;
  shock.gyro_step_radps = Eigen::Vector3d(0.05, -0.03, 0.04) * kDegToRad;
  shock.accel_step_mps2 = Eigen::Vector3d(2.0, -1.5, 1.0) * 1e-3 * kGravity;
  return shock;
}

Fault typical_fault(FaultKind kind, hal::TimeNs at, int target) {
  Fault f;
  if (kind == FaultKind::bias_step) {
    // The same step on each sensor when both are hit.
    f = shock_fault(at, target == kBothTargets ? 0 : target);
    f.target = target;
    return f;
  }
  f.kind = kind;
  f.at = at;
  f.target = target;
  switch (kind) {
    case FaultKind::i2c_nack: f.count = 10; break;
    case FaultKind::stuck_data: f.duration = hal::from_seconds(0.1); break;
    case FaultKind::servo_stall: f.duration = hal::from_seconds(10.0); break;
    case FaultKind::servo_stop_short: f.magnitude = 10.0 * kDegToRad; break;
    case FaultKind::bus_hang: f.duration = hal::from_seconds(10.0); break;
    case FaultKind::bus_low: f.duration = hal::from_seconds(0.5); break;
    case FaultKind::wrong_whoami: f.duration = hal::from_seconds(1.0); break;
    case FaultKind::pwm_gone: f.duration = hal::from_seconds(2.0); break;
    case FaultKind::drdy_missing: f.duration = hal::from_seconds(1.0); break;
    case FaultKind::drdy_spurious: f.duration = hal::from_seconds(1.0); break;
    default: break;  // the rest need nothing more, or keep Fault's defaults
  }
  return f;
}

std::optional<Scenario> make_scenario(std::string_view name, UnitPreset preset) {
  Scenario s;
  s.name = std::string(name);
  s.unit.world = world_config(preset);
  WorldConfig& w = s.unit.world;
  if (name == "lab") {
    s.description = "stationary on a bench, level, constant 25 °C";
    s.default_duration_s = 3600.0;
  } else if (name == "thermal") {
    s.description = "stationary, ambient ramp 20 → 45 °C over one hour";
    w.temperature = TemperatureRamp{.start_c = 20.0, .end_c = 45.0, .duration_s = 3600.0};
    s.default_duration_s = 3600.0;
  } else if (name == "flight") {
    s.description = "flight-like motion: turns with bank, climbs, heading changes, airframe vibration";
    w.motion = FlightMotion{};
    s.default_duration_s = 1800.0;
  } else if (name == "shock") {
    s.description = "stationary; at 10 min sensor 1's biases step (a shock): +180 °/h gyro, +2 mg accel";
    s.unit.faults.push_back(shock_fault(600 * hal::kNsPerSecond, 0));
    s.default_duration_s = 1800.0;
  } else if (name == "turntable") {
    s.description = "on a rate table turning at 10 °/s about the body z axis";
    w.motion = TurntableMotion{.axis_b = Eigen::Vector3d::UnitZ(), .rate_radps = 10.0 * kDegToRad};
    s.default_duration_s = 600.0;
  } else if (name == "calibration-rig") {
    s.description =
        "calibration rig: rotary table (vertical axis), six orientations, each 50 s at rest then swung "
        "0/+90/-90/+90/-90/0 deg at 30 deg/s, 10 s reorientation between them (docs/sim.md)";
    const RotaryTableMotion rig;
    w.motion = rig;
    s.default_duration_s = procedure_duration_s(rig.procedure) + 10.0;
  } else {
    return std::nullopt;
  }
  return s;
}

}  // namespace driftless::sim
