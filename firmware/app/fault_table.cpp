#include "fault_table.hpp"

#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "driftless/firmware/toml_table_reader.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "fault_option.hpp"

namespace driftless::app {
namespace {

using fw::detail::line_of;
using fw::detail::TableReader;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kDphToRadps = kDegToRad / 3600.0;
constexpr double kMgToMps2 = 9.80665e-3;

// Which parameter keys each kind takes, beyond kind, at_s and target.
bool takes(sim::FaultKind kind, std::string_view key) {
  using K = sim::FaultKind;
  if (key == "duration_s") return sim::lasts(kind);
  if (key == "count") return kind == K::i2c_nack;
  if (key == "short_by_deg") return kind == K::servo_stop_short;
  if (key == "gyro_step_dph" || key == "accel_step_mg") return kind == K::bias_step;
  if (key == "who_am_i") return kind == K::wrong_whoami;
  if (key == "register" || key == "xor_mask") return kind == K::register_corrupt;
  if (key == "rate_hz") return kind == K::drdy_spurious;
  if (key == "step_s") return kind == K::clock_jump;
  return true;  // kind, at_s, target, and keys no kind takes (the reader calls those unknown)
}

void read_one(const toml::table& entry, const std::string& prefix, const std::string& file,
              std::vector<fw::ConfigIssue>& issues, std::vector<sim::Fault>& faults) {
  const std::size_t issues_before = issues.size();
  const auto add = [&](const toml::node* node, const std::string& key, std::string message) {
    issues.push_back({file, node != nullptr ? line_of(*node) : line_of(entry), prefix + "." + key, std::move(message)});
  };
  std::optional<sim::FaultKind> kind;
  {
    TableReader r(entry, prefix, file, issues);
    std::string kind_name;
    r.text("kind", kind_name);
    kind = sim::fault_kind_by_name(kind_name);
    if (!r.has("kind")) add(nullptr, "kind", "missing: which fault (" + fault_kind_names() + ")");
    else if (!kind && issues.size() == issues_before)
      add(entry.get("kind"), "kind", "unknown kind '" + kind_name + "'; choose one of " + fault_kind_names());
    if (!kind) {
      // Its other keys cannot be judged; the reader must not call them unknown either.
      for (auto&& [key, node] : entry) r.accept(key.str());
      return;
    }
    for (auto&& [key, node] : entry) {
      if (!takes(*kind, key.str())) add(&node, std::string(key.str()), std::string(sim::to_string(*kind)) + " takes no " + std::string(key.str()));
    }

    double at_s = -1.0;
    r.number("at_s", at_s);
    if (!r.has("at_s")) add(nullptr, "at_s", "missing: when the fault strikes, in seconds of the unit's clock");
    else if (at_s < 0.0) add(entry.get("at_s"), "at_s", "must be 0 or more");

    int target = 0;
    if (const toml::node* t = entry.get("target")) {
      std::string text;
      if (const auto i = t->value_exact<std::int64_t>()) text = std::to_string(*i);
      else if (const auto s = t->value_exact<std::string>()) text = *s;
      const std::optional<int> parsed = fault_target_from(text);
      if (!parsed) add(t, "target", "must be 1, 2 or \"both\"");
      else if (sim::bus_wide(*kind)) add(t, "target", std::string(sim::to_string(*kind)) + " acts on the whole bus: it takes no target");
      else target = *parsed;
    }
    r.accept("target");  // read above, by hand
    sim::Fault f = sim::typical_fault(*kind, hal::from_seconds(std::max(at_s, 0.0)), target);

    if (r.has("duration_s")) {
      double d = 0.0;
      r.number("duration_s", d);
      if (!(d > 0.0)) add(entry.get("duration_s"), "duration_s", "must be above 0");
      f.duration = hal::from_seconds(d);
    }
    r.integer("count", f.count, 1, 1'000'000);
    if (r.has("short_by_deg")) {
      double deg = 0.0;
      r.number("short_by_deg", deg);
      f.magnitude = deg * kDegToRad;
    }
    if (r.has("gyro_step_dph")) {
      Eigen::Vector3d dph = Eigen::Vector3d::Zero();
      r.vector3("gyro_step_dph", dph);
      f.gyro_step_radps = dph * kDphToRadps;
      if (!r.has("accel_step_mg")) f.accel_step_mps2.setZero();  // a step given is the whole step
    }
    if (r.has("accel_step_mg")) {
      Eigen::Vector3d mg = Eigen::Vector3d::Zero();
      r.vector3("accel_step_mg", mg);
      f.accel_step_mps2 = mg * kMgToMps2;
      if (!r.has("gyro_step_dph")) f.gyro_step_radps.setZero();
    }
    r.integer("who_am_i", f.who_am_i, 0, 255);
    r.integer("register", f.register_address, 0, 0x75);
    r.integer("xor_mask", f.xor_mask, 1, 255);
    if (r.has("rate_hz")) {
      r.number("rate_hz", f.rate_hz);
      if (!(f.rate_hz > 0.0 && f.rate_hz <= 1e5)) add(entry.get("rate_hz"), "rate_hz", "must be above 0 and at most 100000");
    }
    if (r.has("step_s")) r.number("step_s", f.step_s);
    if (issues.size() != issues_before) return;
    try {
      sim::validate(f);
    } catch (const std::invalid_argument& e) {
      add(nullptr, "kind", e.what());
      return;
    }
    faults.push_back(f);
  }
}

}  // namespace

FaultTableLoad load_fault_tables(const std::string& text, const std::string& source_name) {
  FaultTableLoad result;
  const std::optional<toml::table> root = fw::detail::parse_document(text, source_name, result.issues);
  if (!root) return result;
  const toml::node* node = root->get("fault");
  if (node == nullptr) return result;
  const toml::array* entries = node->as_array();
  if (entries == nullptr || !(entries->empty() || entries->is_array_of_tables())) {
    result.issues.push_back({source_name, line_of(*node), "fault", "must be tables, each starting [[fault]]"});
    return result;
  }
  for (std::size_t i = 0; i < entries->size(); ++i) {
    read_one(*entries->get(i)->as_table(), "fault[" + std::to_string(i + 1) + "]", source_name, result.issues, result.faults);
  }
  if (!result.issues.empty()) result.faults.clear();
  return result;
}

FaultTableLoad load_fault_tables_file(const std::string& path) { return fw::detail::load_file<FaultTableLoad>(path, load_fault_tables); }

}  // namespace driftless::app
