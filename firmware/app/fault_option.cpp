#include "fault_option.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "driftless/sim_hal/scenarios.hpp"

namespace driftless::app {
namespace {

constexpr std::array kKinds{sim::FaultKind::i2c_nack,      sim::FaultKind::sensor_reset,     sim::FaultKind::stuck_data,
                            sim::FaultKind::fifo_overflow, sim::FaultKind::servo_stall,      sim::FaultKind::servo_stop_short,
                            sim::FaultKind::bias_step,     sim::FaultKind::bus_hang};

bool lasts(sim::FaultKind kind) {
  return kind == sim::FaultKind::stuck_data || kind == sim::FaultKind::servo_stall || kind == sim::FaultKind::bus_hang;
}

std::optional<double> seconds_of(std::string_view text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The next ':'-separated field of `rest`, consumed.
std::string_view take_field(std::string_view& rest) {
  const auto colon = rest.find(':');
  const std::string_view field = rest.substr(0, colon);
  rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
  return field;
}

}  // namespace

std::string fault_kind_names() {
  std::string names;
  for (const sim::FaultKind kind : kKinds) names += (names.empty() ? "" : ", ") + std::string(sim::to_string(kind));
  return names;
}

std::optional<sim::Fault> parse_fault(std::string_view spec, std::string& error) {
  const auto fail = [&](const std::string& why) {
    error = std::string(spec) + ": " + why + " (KIND@T[:D[:TARGET]], e.g. servo_stall@120:30:2)";
    return std::nullopt;
  };
  const auto at = spec.find('@');
  if (at == std::string_view::npos) return fail("no @T");
  sim::Fault fault;
  const std::string_view kind_name = spec.substr(0, at);
  bool known = false;
  for (const sim::FaultKind kind : kKinds) {
    if (sim::to_string(kind) == kind_name) {
      fault.kind = kind;
      known = true;
    }
  }
  if (!known) return fail("unknown kind '" + std::string(kind_name) + "'; choose one of " + fault_kind_names());

  std::string_view rest = spec.substr(at + 1);
  const std::optional<double> t_s = seconds_of(take_field(rest));
  if (!t_s || *t_s < 0.0) return fail("T must be a finite number of seconds, 0 or more");
  fault.at = hal::from_seconds(*t_s);

  const std::string_view duration_text = take_field(rest);
  if (!duration_text.empty()) {
    if (!lasts(fault.kind)) return fail(std::string(kind_name) + " takes no duration D (leave it empty: KIND@T::TARGET)");
    const std::optional<double> d_s = seconds_of(duration_text);
    if (!d_s || *d_s <= 0.0) return fail("D must be a finite number of seconds above 0");
    fault.duration = hal::from_seconds(*d_s);
  } else if (lasts(fault.kind)) {
    fault.duration = hal::from_seconds(fault.kind == sim::FaultKind::stuck_data ? 0.1 : 10.0);
  }

  const std::string_view target_text = take_field(rest);
  if (target_text == "2") fault.target = 1;
  else if (!target_text.empty() && target_text != "1") return fail("TARGET must be 1 or 2");
  if (!rest.empty()) return fail("too many fields");

  switch (fault.kind) {
    case sim::FaultKind::i2c_nack: fault.count = 10; break;
    case sim::FaultKind::servo_stop_short: fault.magnitude = 10.0 * std::numbers::pi / 180.0; break;
    case sim::FaultKind::bias_step: {
      const sim::Fault shock = sim::shock_fault(fault.at, fault.target);
      fault.gyro_step_radps = shock.gyro_step_radps;
      fault.accel_step_mps2 = shock.accel_step_mps2;
      break;
    }
    default: break;
  }
  try {
    sim::validate(fault);
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  return fault;
}

}  // namespace driftless::app
