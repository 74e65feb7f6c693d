#include "driftless/firmware/config_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <numbers>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "driftless/firmware/signing_key_file.hpp"
#include "driftless/firmware/toml_table_reader.hpp"

namespace driftless::fw {
namespace {

using detail::line_of;
using detail::TableReader;

void read_filter(TableReader& r, est::BiasFilterConfig& f) {
  r.number("noise_density1", f.noise_density[0]);
  r.number("noise_density2", f.noise_density[1]);
  r.number("bias_random_walk1", f.bias_random_walk[0]);
  r.number("bias_random_walk2", f.bias_random_walk[1]);
  r.number("bias_correlation_time_s", f.bias_correlation_time_s);
  r.number("initial_sigma", f.initial_sigma);
  r.number("gate_chi2", f.gate_chi2);
  r.integer("max_consecutive_rejections", f.max_consecutive_rejections, 1, 1'000'000);
  r.number("recovery_sigma", f.recovery_sigma);
  r.number("temperature_coefficient_sigma", f.temperature_coefficient_sigma);
  r.number("temperature_coefficient_walk", f.temperature_coefficient_walk);
  r.number("temperature_deadband_c", f.temperature_deadband_c);
}

void read_document(const toml::table& root, const std::string& file, UnitConfig& c, std::vector<ConfigIssue>& issues,
                   std::map<std::string, int>& lines) {
  TableReader top(root, "", file, issues);
  auto& e = c.estimator;
  top.number("sample_rate_hz", e.sample_rate_hz);
  lines["sample_rate_hz"] = top.line("sample_rate_hz");

  const auto section = [&](std::string_view name, auto&& read) {
    if (const toml::table* t = top.subtable(name)) {
      TableReader r(*t, std::string(name), file, issues);
      read(r);
      for (auto&& [key, node] : *t) lines[r.field(key.str())] = line_of(node);
    }
  };
  section("geometry", [&](TableReader& r) {
    r.vector3("axis1", e.geometry.axis[0]);
    r.vector3("axis2", e.geometry.axis[1]);
    r.matrix3("mounting1", e.geometry.mounting[0]);
    r.matrix3("mounting2", e.geometry.mounting[1]);
    // Converted only when given, so that a file without the key keeps the default to the bit.
    if (r.has("landing_sigma_deg")) {
      double landing_sigma_deg = 0.0;
      r.number("landing_sigma_deg", landing_sigma_deg);
      e.geometry.landing_sigma_rad = landing_sigma_deg * std::numbers::pi / 180.0;
    }
    r.boolean("landing_from_gyro", e.geometry.landing_from_gyro);
  });
  section("schedule", [&](TableReader& r) {
    r.number("dwell_s", e.schedule.dwell_s);
    r.number("transit_s", e.schedule.transit_s);
    r.number("settle_s", e.schedule.settle_s);
    double amplitude_deg = e.schedule.amplitude_rad * 180.0 / std::numbers::pi;
    r.number("amplitude_deg", amplitude_deg);
    e.schedule.amplitude_rad = amplitude_deg * std::numbers::pi / 180.0;
  });
  section("gyro", [&](TableReader& r) { read_filter(r, e.gyro); });
  section("step_detector", [&](TableReader& r) {
    r.number("time_constant_s", e.step_detector.time_constant_s);
    r.number("threshold", e.step_detector.threshold);
    r.boolean("widen", e.step_detector.widen);
    r.number("widen_factor", e.step_detector.widen_factor);
    r.boolean("run_uncalibrated", e.step_detector.run_uncalibrated);
  });
  section("accel", [&](TableReader& r) { read_filter(r, e.accel); });
  section("noise_tuning", [&](TableReader& r) {
    r.boolean("enabled", e.noise_tuning.enabled);
    r.number("cluster_s", e.noise_tuning.cluster_s);
    r.integer("min_pairs", e.noise_tuning.min_pairs, 1, 100000000);
    r.integer("memory_pairs", e.noise_tuning.memory_pairs, 1, 100000000);
  });
  section("imu", [&](TableReader& r) {
    r.integer("address1", c.imu.address[0], 0x68, 0x69);
    r.integer("address2", c.imu.address[1], 0x68, 0x69);
    r.integer("gyro_range_dps", c.imu.gyro_range_dps, 250, 2000);
    r.integer("accel_range_g", c.imu.accel_range_g, 2, 16);
    r.integer("dlpf_cfg", c.imu.dlpf_cfg, 0, 6);
    std::string mode = c.imu.read_mode == ImuReadMode::fifo ? "fifo" : "burst";
    r.text("read_mode", mode);
    if (mode == "fifo") c.imu.read_mode = ImuReadMode::fifo;
    else if (mode == "burst") c.imu.read_mode = ImuReadMode::burst;
    else issues.push_back({file, r.line("read_mode"), "imu.read_mode", "must be \"fifo\" or \"burst\""});
    r.boolean("fifo_temperature", c.imu.fifo_temperature);
    r.boolean("align_sample_instants", e.align_sample_instants);
  });
  section("servo", [&](TableReader& r) {
    r.integer("pca9685_address", c.servo.pca9685_address, 0x40, 0x7f);
    r.integer("channel1", c.servo.channel[0], 0, 15);
    r.integer("channel2", c.servo.channel[1], 0, 15);
    r.number("pulse_at_minus_end_us1", c.servo.pulse_at_minus_end_us[0]);
    r.number("pulse_at_minus_end_us2", c.servo.pulse_at_minus_end_us[1]);
    r.number("pulse_at_plus_end_us1", c.servo.pulse_at_plus_end_us[0]);
    r.number("pulse_at_plus_end_us2", c.servo.pulse_at_plus_end_us[1]);
    r.boolean("cut_pulse_at_rest", c.servo.cut_pulse_at_rest);
  });
  section("link", [&](TableReader& r) {
    r.integer("baud", c.link.baud, 1200, 4'000'000);
    r.integer("highres_decimation", c.link.highres_decimation, 1, 10'000);
    r.integer("raw_decimation", c.link.raw_decimation, 0, 10'000);
    r.number("bias_rate_hz", c.link.bias_rate_hz);
    r.number("status_rate_hz", c.link.status_rate_hz);
    r.integer("system_id", c.link.system_id, 1, 255);
    r.integer("component_id", c.link.component_id, 1, 255);
    r.integer("signing_link_id", c.link.signing_link_id, 0, 255);
    if (r.has("accept_unsigned_commands")) {
      bool accept = false;
      r.boolean("accept_unsigned_commands", accept);
      c.link.accept_unsigned_commands = accept;
    }
    r.text("signing_key_file", c.link.signing_key_file);
    if (!c.link.signing_key_file.empty()) {
      const std::filesystem::path named(c.link.signing_key_file);
      if (named.is_relative())
        c.link.signing_key_file = (std::filesystem::path(file).parent_path() / named).lexically_normal().string();
      const SigningKeyLoad key = load_signing_key_file(c.link.signing_key_file);
      if (key.key) c.link.signing_key = key.key;
      else issues.push_back({file, r.line("signing_key_file"), "link.signing_key_file", key.error});
    }
  });
  section("calibration", [&](TableReader& r) {
    r.text("file", c.calibration.file);
    r.boolean("allow_uncalibrated", c.calibration.allow_uncalibrated);
    const std::filesystem::path named(c.calibration.file);
    if (!c.calibration.file.empty() && named.is_relative())
      c.calibration.file = (std::filesystem::path(file).parent_path() / named).lexically_normal().string();
  });
  // [[fault]]: the simulated unit's fault script, read by the driftless program (fault_table.hpp);
  // the unit itself has no use for it.
  top.table_array("fault");
  section("hardware", [&](TableReader& r) {
    r.text("i2c_bus", c.hardware.i2c_bus);
    r.text("gpio_chip", c.hardware.gpio_chip);
    r.text("data_ready_line1", c.hardware.data_ready_line[0]);
    r.text("data_ready_line2", c.hardware.data_ready_line[1]);
    r.text("pwm", c.hardware.pwm);
    if (c.hardware.pwm != "pca9685" && c.hardware.pwm != "sysfs")
      issues.push_back({file, r.line("pwm"), "hardware.pwm", "must be \"pca9685\" or \"sysfs\""});
    r.text("sysfs_pwm_chip", c.hardware.sysfs_pwm_chip);
    r.integer("sysfs_pwm_channel1", c.hardware.sysfs_pwm_channel[0], 0, 1023);
    r.integer("sysfs_pwm_channel2", c.hardware.sysfs_pwm_channel[1], 0, 1023);
    r.text("mcp2221_serial", c.hardware.mcp2221_serial);
    r.integer("i2c_speed_hz", c.hardware.i2c_speed_hz, 10'000, 1'000'000);
  });
}

// The estimator names its fields by struct member; the file spells two of them in degrees.
std::string file_field(const std::string& estimator_field) {
  if (estimator_field == "schedule.amplitude_rad") return "schedule.amplitude_deg";
  if (estimator_field == "geometry.landing_sigma_rad") return "geometry.landing_sigma_deg";
  return estimator_field;
}

}  // namespace

std::string format_issue(const ConfigIssue& issue) {
  if (issue.line > 0) return fmt::format("{}:{}: {}: {}", issue.file, issue.line, issue.field, issue.message);
  return fmt::format("{}: {}: {}", issue.file, issue.field, issue.message);
}

std::vector<ConfigIssue> validate_unit_config(const UnitConfig& c, const std::string& source_name) {
  std::vector<ConfigIssue> issues;
  const auto add = [&](std::string field, std::string message) { issues.push_back({source_name, 0, std::move(field), std::move(message)}); };

  const double internal_rate_hz = (c.imu.dlpf_cfg == 0) ? 8000.0 : 1000.0;
  const double divider = internal_rate_hz / c.estimator.sample_rate_hz - 1.0;
  if (!(c.estimator.sample_rate_hz > 0.0) || std::abs(divider - std::round(divider)) > 1e-9 || divider < 0.0 || divider > 255.0)
    add("sample_rate_hz", fmt::format("the MPU6050 makes {} Hz / (1 + SMPLRT_DIV) with SMPLRT_DIV 0…255 (dlpf_cfg {}): "
                                      "e.g. 1000, 500, 250, 200, 125, 100 Hz",
                                      internal_rate_hz, c.imu.dlpf_cfg));
  if (c.imu.gyro_range_dps != 250 && c.imu.gyro_range_dps != 500 && c.imu.gyro_range_dps != 1000 && c.imu.gyro_range_dps != 2000)
    add("imu.gyro_range_dps", "must be 250, 500, 1000 or 2000");
  if (c.imu.accel_range_g != 2 && c.imu.accel_range_g != 4 && c.imu.accel_range_g != 8 && c.imu.accel_range_g != 16)
    add("imu.accel_range_g", "must be 2, 4, 8 or 16");
  if (c.imu.address[0] == c.imu.address[1]) add("imu.address2", "must differ from imu.address1 (AD0 high on one board, low on the other)");
  if (c.servo.channel[0] == c.servo.channel[1]) add("servo.channel2", "must differ from servo.channel1");
  for (std::size_t i = 0; i < 2; ++i) {
    const auto n = std::to_string(i + 1);
    for (double us : {c.servo.pulse_at_minus_end_us[i], c.servo.pulse_at_plus_end_us[i]}) {
      if (!(us >= 400.0 && us <= 2600.0)) add("servo.pulse_at_*_end_us" + n, "hobby servos take 500…2500 µs pulses");
    }
    if (c.servo.pulse_at_minus_end_us[i] == c.servo.pulse_at_plus_end_us[i])
      add("servo.pulse_at_plus_end_us" + n, "must differ from servo.pulse_at_minus_end_us" + n);
  }
  // Below 0.01 Hz (one message per 100 s) a stream is no longer watched live, and the
  // decimations computed from these rates would leave the integers.
  if (!(c.link.bias_rate_hz >= 0.01 && c.link.bias_rate_hz <= c.estimator.sample_rate_hz))
    add("link.bias_rate_hz", "must be from 0.01 Hz to the sample rate");
  if (!(c.link.status_rate_hz >= 0.01 && c.link.status_rate_hz <= 50.0)) add("link.status_rate_hz", "must be from 0.01 to 50 Hz");

  for (const est::ConfigError& e : est::validate(c.estimator)) add(file_field(e.field), e.message);
  return issues;
}

ConfigLoad load_config_text(const std::string& text, const std::string& source_name) {
  ConfigLoad result;
  const std::optional<toml::table> parsed = detail::parse_document(text, source_name, result.issues);
  if (!parsed) return result;
  const toml::table& root = *parsed;
  UnitConfig config;
  std::map<std::string, int> lines;
  read_document(root, source_name, config, result.issues, lines);
  if (!result.issues.empty()) return result;
  for (ConfigIssue& issue : validate_unit_config(config, source_name)) {
    if (auto it = lines.find(issue.field); it != lines.end()) issue.line = it->second;
    result.issues.push_back(std::move(issue));
  }
  if (result.issues.empty()) result.config = config;
  return result;
}

ConfigLoad load_config_file(const std::string& path) { return detail::load_file<ConfigLoad>(path, load_config_text); }

}  // namespace driftless::fw
