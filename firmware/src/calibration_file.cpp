#include "driftless/firmware/calibration_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "driftless/firmware/toml_table_reader.hpp"

namespace driftless::fw {
namespace {

using detail::line_of;
using detail::TableReader;

constexpr std::string_view kFormatName = "driftless-calibration";

std::string sensor_table(std::size_t i) { return "sensor" + std::to_string(i + 1); }
std::string servo_table(std::size_t i) { return "servo" + std::to_string(i + 1); }
std::string_view end_name(std::size_t end) { return end == est::kMinusEnd ? "minus" : "plus"; }

// fmt's shortest representation reads back to the same double, which keeps the id stable; a
// whole number gets ".0" so TOML keeps it a float.
std::string number(double v) {
  std::string text = fmt::format("{}", v);
  if (text.find_first_of(".eEni") == std::string::npos) text += ".0";
  return text;
}

std::string row3(const Eigen::Vector3d& v) { return fmt::format("[{}, {}, {}]", number(v.x()), number(v.y()), number(v.z())); }

std::string matrix(const Eigen::Matrix3d& m) {
  return fmt::format("[{}, {}, {}]", row3(m.row(0).transpose()), row3(m.row(1).transpose()), row3(m.row(2).transpose()));
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// Every field after the header, as format_calibration_file() writes it, and the FNV-1a of that
// text: a reader formats what it parsed again, so any edited value changes the check.
std::string described_fields(const CalibrationFile& file);
std::uint32_t content_check(const std::string& fields);

// Every parameter must be present: a calibration with a silently defaulted matrix is worse than none.
class Required {
 public:
  Required(const toml::table& table, const std::string& prefix, const std::string& file, std::vector<ConfigIssue>& issues)
      : table_(table), prefix_(prefix), file_(file), issues_(issues) {}
  void operator()(std::string_view key) {
    if (!table_.contains(key)) issues_.push_back({file_, 0, prefix_ + "." + std::string(key), "is missing"});
  }

 private:
  const toml::table& table_;
  const std::string& prefix_;
  const std::string& file_;
  std::vector<ConfigIssue>& issues_;
};

void read_document(const toml::table& root, const std::string& file, CalibrationFile& c, std::vector<ConfigIssue>& issues) {
  TableReader top(root, "", file, issues);
  std::string format;
  top.text("format", format);
  if (format != kFormatName)
    issues.push_back({file, top.line("format"), "format", fmt::format("must be \"{}\": this is not a calibration file", kFormatName)});
  int version = 0;
  top.integer("version", version, 1, 1'000'000);
  if (version != kCalibrationFormatVersion)
    issues.push_back({file, top.line("version"), "version",
                      fmt::format("is {}; this program reads version {} (re-run driftless-calibrate)", version,
                                  kCalibrationFormatVersion)});
  std::string id_text;
  top.text("id", id_text);
  std::string check_text;  // absent from files written before the check existed
  top.text("content_check", check_text);
  top.text("created_utc", c.created_utc);
  top.text("tool", c.tool);
  top.number("latitude_deg", c.latitude_deg);
  top.number("table_rate_dps", c.table_rate_dps);
  top.strings("recordings", c.recordings);
  for (const std::string_view key : {"format", "version", "id"}) {
    if (!root.contains(key)) issues.push_back({file, 0, std::string(key), "is missing"});
  }

  // Every per-sensor and per-servo table must be there: a missing one is named, not defaulted.
  const auto required_table = [&](const std::string& name) {
    const toml::table* t = top.subtable(name);
    if (t == nullptr) issues.push_back({file, 0, name, "is missing"});
    return t;
  };
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string name = sensor_table(i);
    const toml::table* t = required_table(name);
    if (t == nullptr) continue;
    TableReader r(*t, name, file, issues);
    Required need(*t, name, file, issues);
    est::SensorCalibration& s = c.calibration.sensors[i];
    SensorCalibrationSigma& sigma = c.sigma[i];
    const auto both = [&](std::string_view key, Eigen::Matrix3d& value, Eigen::Matrix3d& value_sigma) {
      need(key);
      r.matrix3(key, value);
      r.matrix3(std::string(key) + "_sigma", value_sigma);
    };
    both("accel_scale_misalignment", s.accel_scale_misalignment, sigma.accel_scale_misalignment);
    both("gyro_scale_misalignment", s.gyro_scale_misalignment, sigma.gyro_scale_misalignment);
    both("gyro_g_sensitivity_s", s.gyro_g_sensitivity, sigma.gyro_g_sensitivity);
    CalibrationResiduals& res = c.residuals;
    r.number("accel_rest_residual_rms_mps2", res.accel_rest_rms_mps2[i]);
    r.number("gyro_rest_residual_rms_radps", res.gyro_rest_rms_radps[i]);
    r.number("gyro_swing_residual_rms_radps", res.gyro_swing_rms_radps[i]);
    r.integer("rest_windows", res.rest_windows[i], 0, 1'000'000'000);
    r.integer("swing_windows", res.swing_windows[i], 0, 1'000'000'000);
  }

  for (std::size_t i = 0; i < 2; ++i) {
    const std::string name = servo_table(i);
    const toml::table* t = required_table(name);
    if (t == nullptr) continue;
    TableReader r(*t, name, file, issues);
    Required need(*t, name, file, issues);
    est::EndpointCalibration ends;
    for (std::size_t end = 0; end < 2; ++end) {
      const std::string prefix(end_name(end));
      need(prefix + "_angle_rad");
      need(prefix + "_sensor_to_body");
      r.number(prefix + "_angle_rad", ends.angle_rad[end]);
      r.matrix3(prefix + "_sensor_to_body", ends.sensor_to_body[end]);
      r.vector3(prefix + "_rotation_sigma_rad", c.endpoint_sigma[i].rotation_rad[end]);
    }
    c.calibration.endpoints[i] = ends;
    if (t->contains("landing_sigma_rad")) {
      double landing_sigma = 0.0;
      r.number("landing_sigma_rad", landing_sigma);
      c.calibration.landing_sigma_rad[i] = landing_sigma;
    }
  }

  c.calibration.id = est::calibration_id(c.calibration);
  const bool id_shaped = id_text.size() == 8 && id_text.find_first_not_of("0123456789abcdef") == std::string::npos;
  if (root.contains("id") && !id_shaped)
    issues.push_back({file, top.line("id"), "id", "must be the 8 hex digits driftless-calibrate wrote"});
  else if (id_shaped && id_text != format_calibration_id(c.calibration.id))
    issues.push_back({file, top.line("id"), "id",
                      fmt::format("is {} but the parameters give {}: the file was changed after driftless-calibrate wrote "
                                  "it (re-run the fit, or correct the id if the edit was deliberate)",
                                  id_text, format_calibration_id(c.calibration.id))});
  if (root.contains("content_check") && check_text != format_calibration_id(content_check(described_fields(c))))
    issues.push_back({file, top.line("content_check"), "content_check",
                      "does not match the file's sigmas, residuals or provenance: the file was changed after "
                      "driftless-calibrate wrote it (re-run the fit)"});
}

}  // namespace

std::string format_calibration_id(std::uint32_t id) { return fmt::format("{:08x}", id); }

CalibrationChoice choose_calibration(UnitConfig& config, const std::string& command_line_file, bool command_line_uncalibrated) {
  CalibrationChoice choice;
  if (command_line_uncalibrated && !command_line_file.empty()) {
    choice.errors.push_back("--calibration and --uncalibrated contradict each other: give one");
    return choice;
  }
  const std::string path = command_line_uncalibrated ? std::string() : (command_line_file.empty() ? config.calibration.file : command_line_file);
  if (path.empty()) {
    if (!(command_line_uncalibrated || config.calibration.allow_uncalibrated)) {
      choice.errors.push_back(
          "no calibration: pass --calibration FILE.toml (written by driftless-calibrate, see docs/calibration.md) or name it "
          "in the configuration's [calibration] file; to run uncalibrated on purpose, pass --uncalibrated or set "
          "[calibration] allow_uncalibrated = true");
      return choice;
    }
    choice.ok = true;
    choice.description = "uncalibrated (scale, misalignment, g-sensitivity and servo end points nominal)";
    return choice;
  }
  const CalibrationLoad load = load_calibration_file(path);
  if (!load.file) {
    for (const ConfigIssue& issue : load.issues) choice.errors.push_back(format_issue(issue));
    choice.errors.push_back(fmt::format("calibration file {} has {} problem(s); nothing was started", path, load.issues.size()));
    return choice;
  }
  est::apply_calibration(load.file->calibration, config.estimator);
  for (const ConfigIssue& issue : validate_unit_config(config, path)) choice.errors.push_back(format_issue(issue));
  if (!choice.errors.empty()) return choice;
  choice.ok = true;
  choice.description = fmt::format("calibration {} ({}, fitted {})", format_calibration_id(load.file->calibration.id), path,
                                   load.file->created_utc.empty() ? "at an unknown time" : load.file->created_utc);
  return choice;
}

CalibrationLoad load_calibration_text(const std::string& text, const std::string& source_name) {
  CalibrationLoad result;
  const std::optional<toml::table> parsed = detail::parse_document(text, source_name, result.issues);
  if (!parsed) return result;
  const toml::table& root = *parsed;
  CalibrationFile file;
  read_document(root, source_name, file, result.issues);
  if (!result.issues.empty()) return result;
  // The estimator's own checks (plausible matrices, proper rotations), named as the file names them.
  est::EstimatorConfig probe;
  est::apply_calibration(file.calibration, probe);
  for (const est::ConfigError& e : est::validate(probe)) {
    constexpr std::string_view prefix = "calibration.";
    std::string field = e.field.starts_with(prefix) ? e.field.substr(prefix.size()) : e.field;
    result.issues.push_back({source_name, 0, field, e.message});
  }
  if (result.issues.empty()) result.file = std::move(file);
  return result;
}

CalibrationLoad load_calibration_file(const std::string& path) { return detail::load_file<CalibrationLoad>(path, load_calibration_text); }

std::string format_calibration_file(const CalibrationFile& file) {
  const std::uint32_t id = est::calibration_id(file.calibration);
  std::string out;
  out += "# driftless calibration: scale/misalignment, gyro g-sensitivity and servo end-point rotations.\n";
  out += "# Written by driftless-calibrate (docs/calibration.md). The id covers every parameter, the\n";
  out += "# content_check everything below it (sigmas, residuals, provenance): edit nothing by hand,\n";
  out += "# re-run the fit instead. SI units; *_sigma are one-sigma uncertainties.\n";
  const std::string fields = described_fields(file);
  out += fmt::format("format = {}\nversion = {}\nid = {}\ncontent_check = {}\n", quoted(std::string(kFormatName)),
                     kCalibrationFormatVersion, quoted(format_calibration_id(id)), quoted(format_calibration_id(content_check(fields))));
  return out + fields;
}

namespace {

std::string described_fields(const CalibrationFile& file) {
  std::string out;
  out += fmt::format("created_utc = {}\ntool = {}\n", quoted(file.created_utc), quoted(file.tool));
  std::string list;
  for (const std::string& r : file.recordings) list += (list.empty() ? "" : ", ") + quoted(r);
  out += fmt::format("recordings = [{}]\nlatitude_deg = {}\ntable_rate_dps = {}\n", list, number(file.latitude_deg),
                     number(file.table_rate_dps));
  for (std::size_t i = 0; i < 2; ++i) {
    const est::SensorCalibration& s = file.calibration.sensors[i];
    const SensorCalibrationSigma& sigma = file.sigma[i];
    out += fmt::format("\n[{}]\n# m_a = C_a·f_S + b_a (C_a symmetric);  m_g = C_g·ω_S + b_g + G·f_S, G in (rad/s)/(m/s²)\n",
                       sensor_table(i));
    out += fmt::format("accel_scale_misalignment = {}\naccel_scale_misalignment_sigma = {}\n", matrix(s.accel_scale_misalignment),
                       matrix(sigma.accel_scale_misalignment));
    out += fmt::format("gyro_scale_misalignment = {}\ngyro_scale_misalignment_sigma = {}\n", matrix(s.gyro_scale_misalignment),
                       matrix(sigma.gyro_scale_misalignment));
    out += fmt::format("gyro_g_sensitivity_s = {}\ngyro_g_sensitivity_s_sigma = {}\n", matrix(s.gyro_g_sensitivity),
                       matrix(sigma.gyro_g_sensitivity));
    const CalibrationResiduals& r = file.residuals;
    out += "# how well the model fits: RMS of the window-mean residuals, and the windows used\n";
    out += fmt::format("accel_rest_residual_rms_mps2 = {}\ngyro_rest_residual_rms_radps = {}\ngyro_swing_residual_rms_radps = {}\n",
                       number(r.accel_rest_rms_mps2[i]), number(r.gyro_rest_rms_radps[i]), number(r.gyro_swing_rms_radps[i]));
    out += fmt::format("rest_windows = {}\nswing_windows = {}\n", r.rest_windows[i], r.swing_windows[i]);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const est::EndpointCalibration ends = file.calibration.endpoints[i].value_or(est::EndpointCalibration{});
    out += fmt::format("\n[{}]\n# R_i (S_i to B) reached at each end, measured at the de-rotation angle given\n", servo_table(i));
    for (std::size_t end = 0; end < 2; ++end) {
      const std::string_view e = end_name(end);
      out += fmt::format("{}_angle_rad = {}\n{}_sensor_to_body = {}\n{}_rotation_sigma_rad = {}\n", e, number(ends.angle_rad[end]), e,
                         matrix(ends.sensor_to_body[end]), e, row3(file.endpoint_sigma[i].rotation_rad[end]));
    }
    if (const auto& landing_sigma = file.calibration.landing_sigma_rad[i]) {
      out += "# where a move really comes to rest about the mean end point: one sigma per move\n";
      out += fmt::format("landing_sigma_rad = {}\n", number(*landing_sigma));
    }
  }
  return out;
}

std::uint32_t content_check(const std::string& fields) {
  std::uint32_t h = est::kFnv1aOffset;
  for (const char c : fields) est::fnv1a_add(h, static_cast<std::uint8_t>(c));
  return h;
}

}  // namespace

bool write_calibration_file(const std::string& path, const CalibrationFile& file, std::string& error) {
  const std::string text = format_calibration_file(file);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out << text;
  if (out) out.flush();
  if (!out) {
    error = "cannot write " + path + " (does the folder exist, and may this user write it?)";
    return false;
  }
  return true;
}

}  // namespace driftless::fw
