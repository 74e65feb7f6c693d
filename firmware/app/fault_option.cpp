#include "fault_option.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "driftless/sim_hal/scenarios.hpp"

namespace driftless::app {
namespace {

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
  for (const sim::FaultKind kind : sim::kAllFaultKinds) names += (names.empty() ? "" : ", ") + std::string(sim::to_string(kind));
  return names;
}

std::optional<int> fault_target_from(std::string_view text) {
  if (text == "1") return 0;
  if (text == "2") return 1;
  if (text == "both") return sim::kBothTargets;
  return std::nullopt;
}

std::optional<sim::Fault> parse_fault(std::string_view spec, std::string& error) {
  const auto fail = [&](const std::string& why) {
    error = std::string(spec) + ": " + why + " (KIND@T[:D[:TARGET]], e.g. servo_stall@120:30:2)";
    return std::nullopt;
  };
  const auto at = spec.find('@');
  if (at == std::string_view::npos) return fail("no @T");
  const std::string_view kind_name = spec.substr(0, at);
  const std::optional<sim::FaultKind> kind = sim::fault_kind_by_name(kind_name);
  if (!kind) return fail("unknown kind '" + std::string(kind_name) + "'; choose one of " + fault_kind_names());

  std::string_view rest = spec.substr(at + 1);
  const std::optional<double> t_s = seconds_of(take_field(rest));
  if (!t_s || *t_s < 0.0) return fail("T must be a finite number of seconds, 0 or more");
  const std::string_view duration_text = take_field(rest);
  const std::string_view target_text = take_field(rest);
  if (!rest.empty()) return fail("too many fields");
  int target = 0;
  if (!target_text.empty()) {
    const std::optional<int> t = fault_target_from(target_text);
    if (!t) return fail("TARGET must be 1, 2 or both");
    if (sim::bus_wide(*kind)) return fail(std::string(kind_name) + " acts on the whole bus: it takes no TARGET");
    target = *t;
  }
  sim::Fault fault = sim::typical_fault(*kind, hal::from_seconds(*t_s), target);
  if (!duration_text.empty()) {
    if (!sim::lasts(*kind)) return fail(std::string(kind_name) + " takes no duration D (leave it empty: KIND@T::TARGET)");
    const std::optional<double> d_s = seconds_of(duration_text);
    if (!d_s || *d_s <= 0.0) return fail("D must be a finite number of seconds above 0");
    fault.duration = hal::from_seconds(*d_s);
  }
  try {
    sim::validate(fault);
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  return fault;
}

}  // namespace driftless::app
