#include "world_variants.hpp"

#include <array>
#include <variant>

namespace driftless::bench {
namespace {

constexpr std::array<WorldVariant, 14> kVariants{{
    {"none", "all error terms on (the preset as it is)"},
    {"no_g_sensitivity", "gyro g-sensitivity G = 0"},
    {"no_scale_misalignment", "scale factor and cross-axis C = I (gyro and accelerometer)"},
    {"ideal_servo", "servo lands exactly on its command (no end-point offset, repeatability, backlash)"},
    {"no_vibration_coupling", "a servo move does not shake the other sensor"},
    {"no_lever_arm", "no centripetal/tangential terms at the sensors"},
    {"no_temperature_terms", "bias temperature coefficients k1 = k2 = 0"},
    {"no_in_run_bias", "no in-run random walk or Gauss-Markov bias"},
    {"no_airframe_vibration", "flight: airframe vibration off (rate and linear), manoeuvres kept"},
    {"straight_and_level", "flight: one straight, level leg at the same speed (no turns, climbs), vibration kept"},
    {"same_sample_instants",
     "both chips on sensor 1's sample clock: same frequency and the same tick instants (SimUnitConfig::common_sample_clock)"},
    {"servo_backlash", "each servo's gear train has 1° of play (the horn stays up to 0.5° behind the motor)"},
    {"servo_backlash_2deg", "each servo's gear train has 2° of play (hobby servos: 0.5–2°)"},
    {"double_repeatability", "each servo move lands within ±0.4° of its mean instead of ±0.2°"},
}};

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void zero_scale(sim::TriadErrorSpec& t) {
  t.scale_nominal.setZero();
  t.scale_spread.setZero();
  t.cross_axis_nominal.setZero();
  t.cross_axis_spread = 0.0;
}

void zero_temperature(sim::TriadErrorSpec& t) {
  t.temp_linear_nominal.setZero();
  t.temp_linear_spread.setZero();
  t.temp_quadratic_nominal.setZero();
  t.temp_quadratic_spread.setZero();
}

}  // namespace

std::span<const WorldVariant> world_variants() { return kVariants; }

namespace {

bool apply_one(std::string_view key, sim::SimUnitConfig& unit) {
  sim::WorldConfig& world = unit.world;
  if (key == "none") return true;
  if (key == "no_airframe_vibration") {
    // Only the amplitudes: the components' seeded phases and directions are drawn as before.
    if (auto* flight = std::get_if<sim::FlightMotion>(&world.motion)) {
      flight->vibration.accel_rms_mps2 = 0.0;
      flight->vibration.rate_rms_radps = 0.0;
    }
    return true;
  }
  if (key == "straight_and_level") {
    if (auto* flight = std::get_if<sim::FlightMotion>(&world.motion)) {
      double cycle_s = 0.0;
      for (const sim::FlightLeg& leg : flight->legs) cycle_s += leg.duration_s;
      flight->legs = {sim::FlightLeg{.duration_s = cycle_s, .turn_rate_radps = 0.0, .climb_angle_rad = 0.0}};
    }
    return true;
  }
  if (key == "same_sample_instants") {
    unit.common_sample_clock = true;
    return true;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    sim::SensorErrorSpec& s = world.sensors[i];
    if (key == "no_g_sensitivity") {
      s.g_sensitivity_nominal.setZero();
      s.g_sensitivity_spread = 0.0;
    } else if (key == "no_scale_misalignment") {
      zero_scale(s.gyro);
      zero_scale(s.accel);
    } else if (key == "ideal_servo") {
      world.servos[i] = sim::servo_config(sim::UnitPreset::ideal);
    } else if (key == "servo_backlash") {
      world.servos[i].backlash_rad = 1.0 * kDeg;
    } else if (key == "servo_backlash_2deg") {
      world.servos[i].backlash_rad = 2.0 * kDeg;
    } else if (key == "double_repeatability") {
      world.servos[i].repeatability_rad *= 2.0;
    } else if (key == "no_vibration_coupling") {
      world.effects.vibration_coupling = false;
    } else if (key == "no_lever_arm") {
      world.effects.lever_arm = false;
    } else if (key == "no_temperature_terms") {
      zero_temperature(s.gyro);
      zero_temperature(s.accel);
    } else if (key == "no_in_run_bias") {
      s.gyro.random_walk_density = s.gyro.gauss_markov_sigma = 0.0;
      s.accel.random_walk_density = s.accel.gauss_markov_sigma = 0.0;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

bool apply_variant(std::string_view key, sim::SimUnitConfig& unit) {
  while (true) {
    const std::size_t plus = key.find('+');
    if (!apply_one(key.substr(0, plus), unit)) return false;
    if (plus == std::string_view::npos) return true;
    key.remove_prefix(plus + 1);
  }
}

}  // namespace driftless::bench
