// The calibration file: what driftless-calibrate writes reads back bit for bit; a damaged,
// edited, incomplete or foreign file is refused naming what is wrong; and the firmware and
// replay choose their calibration by the same rule.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "driftless/firmware/calibration_file.hpp"
#include "driftless/firmware/config_file.hpp"

namespace driftless::fw {
namespace {

namespace fs = std::filesystem;

CalibrationFile example() {
  CalibrationFile f;
  est::Calibration& c = f.calibration;
  for (std::size_t i = 0; i < 2; ++i) {
    const double k = static_cast<double>(i + 1);
    c.sensors[i].accel_scale_misalignment << 1.0 + 0.01 * k, 0.002, -0.001, 0.002, 0.99, 0.003, -0.001, 0.003, 1.004;
    c.sensors[i].gyro_scale_misalignment << 1.02, 0.01 * k, 0.0, -0.01, 0.97, 0.004, 0.002, -0.003, 1.0 / 3.0;
    c.sensors[i].gyro_scale_misalignment(2, 2) = 1.0 + 1.0 / 3.0 * 0.01;
    c.sensors[i].gyro_g_sensitivity = Eigen::Matrix3d::Constant(1.7e-4 / k);
    est::EndpointCalibration ends;
    ends.angle_rad = {-1.5707963267948966 - 0.001 * k, 1.5707963267948966 + 0.0007};
    // Near the nominal geometry (servo 1 turns about z, servo 2 about x), slightly tilted.
    const Eigen::Vector3d axis = i == 0 ? Eigen::Vector3d(0.01, 0.02, 1.0).normalized() : Eigen::Vector3d(1.0, -0.01, 0.02 * k).normalized();
    ends.sensor_to_body[0] = Eigen::AngleAxisd(-1.55, axis).toRotationMatrix();
    ends.sensor_to_body[1] = Eigen::AngleAxisd(1.6, axis).toRotationMatrix();
    c.endpoints[i] = ends;
    f.sigma[i].gyro_g_sensitivity = Eigen::Matrix3d::Constant(1e-6);
    f.endpoint_sigma[i].rotation_rad[1] = Eigen::Vector3d(1e-4, 2e-4, 3e-4);
    f.residuals.accel_rest_rms_mps2[i] = 1e-3 * k;
    f.residuals.rest_windows[i] = 600;
  }
  // Servo 2 as a file written before the fit reported the landing spread.
  c.landing_sigma_rad = {0.0021, std::nullopt};
  c.id = est::calibration_id(c);
  f.created_utc = "2026-12-14T05:00:00Z";
  f.tool = "driftless-calibrate test";
  f.recordings = {"cal \"a\".tlog", "b.csv"};
  f.latitude_deg = 52.0;
  f.table_rate_dps = 30.0;
  return f;
}

bool names(const CalibrationLoad& load, const std::string& field) {
  for (const auto& issue : load.issues)
    if (issue.field == field) return true;
  return false;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Found by fuzz_calibration_toml: an empty key ('' = ...) was reported with an empty field name.
TEST(CalibrationFile, AnEmptyKeyIsNamedAsTheFileSpellsIt) {
  const CalibrationLoad load = load_calibration_text("''='='\n[sensor1]\n\"\" = 1\n", "empty.toml");
  ASSERT_FALSE(load.file.has_value());
  for (const auto& issue : load.issues) EXPECT_FALSE(issue.field.empty()) << format_issue(issue);
  EXPECT_TRUE(names(load, "\"\"")) << (load.issues.empty() ? "" : format_issue(load.issues.front()));
  EXPECT_TRUE(names(load, "sensor1.\"\""));
}

TEST(CalibrationFile, WrittenFileReadsBackBitForBit) {
  const CalibrationFile original = example();
  const CalibrationLoad load = load_calibration_text(format_calibration_file(original), "cal.toml");
  ASSERT_TRUE(load.file) << (load.issues.empty() ? "" : format_issue(load.issues.front()));
  const CalibrationFile& back = *load.file;
  EXPECT_EQ(back.calibration.id, original.calibration.id);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.calibration.sensors[i].gyro_scale_misalignment, original.calibration.sensors[i].gyro_scale_misalignment);
    EXPECT_EQ(back.calibration.sensors[i].accel_scale_misalignment, original.calibration.sensors[i].accel_scale_misalignment);
    EXPECT_EQ(back.calibration.sensors[i].gyro_g_sensitivity, original.calibration.sensors[i].gyro_g_sensitivity);
    EXPECT_EQ(back.calibration.endpoints[i]->sensor_to_body[1], original.calibration.endpoints[i]->sensor_to_body[1]);
    EXPECT_EQ(back.calibration.endpoints[i]->angle_rad[0], original.calibration.endpoints[i]->angle_rad[0]);
    EXPECT_EQ(back.sigma[i].gyro_g_sensitivity, original.sigma[i].gyro_g_sensitivity);
    EXPECT_EQ(back.endpoint_sigma[i].rotation_rad[1], original.endpoint_sigma[i].rotation_rad[1]);
    EXPECT_EQ(back.residuals.accel_rest_rms_mps2[i], original.residuals.accel_rest_rms_mps2[i]);
    EXPECT_EQ(back.residuals.rest_windows[i], 600);
    EXPECT_EQ(back.calibration.landing_sigma_rad[i], original.calibration.landing_sigma_rad[i]);
  }
  EXPECT_EQ(back.recordings, original.recordings);
  EXPECT_EQ(back.created_utc, original.created_utc);
}

TEST(CalibrationFile, AFileWithoutLandingSpreadsKeepsItsId) {
  CalibrationFile file = example();
  const std::uint32_t with_spread = file.calibration.id;
  file.calibration.landing_sigma_rad = {};
  file.calibration.id = est::calibration_id(file.calibration);
  EXPECT_NE(file.calibration.id, with_spread);
  const std::string text = format_calibration_file(file);
  EXPECT_EQ(text.find("landing_sigma_rad"), std::string::npos);
  const CalibrationLoad load = load_calibration_text(text, "cal.toml");
  ASSERT_TRUE(load.file) << (load.issues.empty() ? "" : format_issue(load.issues.front()));
  EXPECT_EQ(load.file->calibration.id, file.calibration.id);
  EXPECT_FALSE(load.file->calibration.landing_sigma_rad[0].has_value());
}

TEST(CalibrationFile, NegativeZeroAndWholeNumbersKeepTheId) {
  CalibrationFile file = example();
  file.calibration.sensors[0].gyro_g_sensitivity(1, 1) = -0.0;
  file.calibration.sensors[1].gyro_scale_misalignment(2, 0) = 0.0;
  file.calibration.id = est::calibration_id(file.calibration);
  const std::string text = format_calibration_file(file);
  EXPECT_NE(text.find("-0.0"), std::string::npos);
  const CalibrationLoad load = load_calibration_text(text, "cal.toml");
  ASSERT_TRUE(load.file) << (load.issues.empty() ? "" : format_issue(load.issues.front()));
  EXPECT_EQ(load.file->calibration.id, file.calibration.id);
}

TEST(CalibrationFile, EndPointsOfAnotherUnitOrSwappedAreRefused) {
  CalibrationFile swapped = example();
  std::swap(swapped.calibration.endpoints[0]->sensor_to_body[0], swapped.calibration.endpoints[0]->sensor_to_body[1]);
  swapped.calibration.id = est::calibration_id(swapped.calibration);
  EXPECT_TRUE(names(load_calibration_text(format_calibration_file(swapped), "c"), "servo1.minus_sensor_to_body"));
  CalibrationFile other_axis = example();
  other_axis.calibration.endpoints[1] = other_axis.calibration.endpoints[0];  // servo 1's ends for servo 2
  other_axis.calibration.id = est::calibration_id(other_axis.calibration);
  EXPECT_TRUE(names(load_calibration_text(format_calibration_file(other_axis), "c"), "servo2.plus_sensor_to_body"));
}

TEST(CalibrationFile, EditedParameterIsRefusedByItsId) {
  const std::string text = format_calibration_file(example());
  const std::string edited = replaced(text, "gyro_g_sensitivity_s = [[0.00017,", "gyro_g_sensitivity_s = [[0.00018,");
  const CalibrationLoad load = load_calibration_text(edited, "cal.toml");
  EXPECT_FALSE(load.file);
  EXPECT_TRUE(names(load, "id"));
  // Blanking the id does not get an edit past the check.
  const std::string id_line = "id = \"" + format_calibration_id(example().calibration.id) + "\"";
  EXPECT_TRUE(names(load_calibration_text(replaced(edited, id_line, "id = \"\""), "cal.toml"), "id"));
}

// The id covers what the estimator uses; the content check covers the rest of what the file
// claims (how sure the fit was, where and how it was made), so an edited sigma, latitude or
// residual is refused too. A file from before the check existed still reads.
TEST(CalibrationFile, EditedSigmaLatitudeOrResidualIsRefusedByTheContentCheck) {
  const std::string text = format_calibration_file(example());
  ASSERT_TRUE(load_calibration_text(text, "cal.toml").file);
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"latitude_deg = 52.0", "latitude_deg = 51.0"},
           {"gyro_g_sensitivity_s_sigma = [[1e-06,", "gyro_g_sensitivity_s_sigma = [[1e-07,"},
           {"accel_rest_residual_rms_mps2 = 0.001", "accel_rest_residual_rms_mps2 = 0.0001"},
           {"rest_windows = 600", "rest_windows = 6000"},
           {"tool = \"driftless-calibrate test\"", "tool = \"by hand\""}}) {
    const CalibrationLoad load = load_calibration_text(replaced(text, from, to), "cal.toml");
    EXPECT_FALSE(load.file) << to;
    EXPECT_TRUE(names(load, "content_check")) << to;
    EXPECT_FALSE(names(load, "id")) << to;  // no parameter changed
  }
  const auto check_at = text.find("content_check = ");
  ASSERT_NE(check_at, std::string::npos);
  const std::string older = text.substr(0, check_at) + text.substr(text.find('\n', check_at) + 1);
  const CalibrationLoad load = load_calibration_text(older, "cal.toml");
  ASSERT_TRUE(load.file) << (load.issues.empty() ? "" : format_issue(load.issues.front()));
  EXPECT_EQ(load.file->calibration.id, example().calibration.id);
}

TEST(CalibrationFile, MissingUnknownForeignAndImplausibleAreNamed) {
  const std::string text = format_calibration_file(example());
  const auto line_start = text.find("gyro_scale_misalignment = ");
  std::string missing = text;
  missing.erase(line_start, text.find('\n', line_start) - line_start + 1);
  EXPECT_TRUE(names(load_calibration_text(missing, "c"), "sensor1.gyro_scale_misalignment"));

  EXPECT_TRUE(names(load_calibration_text(replaced(text, "[servo2]\n", "[servo2]\nminus_angle_deg = 3\n"), "c"),
                    "servo2.minus_angle_deg"));
  EXPECT_TRUE(names(load_calibration_text("sample_rate_hz = 200\n", "driftless.toml"), "format"));
  EXPECT_TRUE(names(load_calibration_text(replaced(text, "version = 1", "version = 2"), "c"), "version"));
  EXPECT_TRUE(names(load_calibration_text("format = \"driftless-calibration\"\nversion = [", "c"), "(syntax)"));

  // A matrix in °/s per g where (rad/s)/(m/s²) belongs: caught by the estimator's plausibility check.
  CalibrationFile wrong_units = example();
  wrong_units.calibration.sensors[1].gyro_g_sensitivity(0, 0) = 0.1;
  const CalibrationLoad load = load_calibration_text(format_calibration_file(wrong_units), "c");
  EXPECT_FALSE(load.file);
  EXPECT_TRUE(names(load, "sensor2.gyro_g_sensitivity_s"));
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("driftless_calfile_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(CalibrationChoice, NoCalibrationRunsOnlyWhenTheConfigurationSaysSo) {
  UnitConfig config;
  const CalibrationChoice refused = choose_calibration(config, "", false);
  EXPECT_FALSE(refused.ok);
  ASSERT_FALSE(refused.errors.empty());
  EXPECT_NE(refused.errors.back().find("--uncalibrated"), std::string::npos);
  EXPECT_TRUE(choose_calibration(config, "", true).ok);
  config.calibration.allow_uncalibrated = true;
  const CalibrationChoice allowed = choose_calibration(config, "", false);
  EXPECT_TRUE(allowed.ok);
  EXPECT_EQ(config.estimator.calibration_id, 0u);
  EXPECT_FALSE(choose_calibration(config, "x.toml", true).ok);  // contradictory
}

TEST(CalibrationChoice, NamedFileIsLoadedAppliedOrRefused) {
  const TempDir dir;
  const CalibrationFile file = example();
  std::string error;
  ASSERT_TRUE(write_calibration_file((dir.path / "cal.toml").string(), file, error)) << error;
  {
    std::ofstream unit(dir.path / "unit.toml");
    unit << "[calibration]\nfile = \"cal.toml\"\n";
  }
  const ConfigLoad load = load_config_file((dir.path / "unit.toml").string());
  ASSERT_TRUE(load.config);
  UnitConfig config = *load.config;
  // Relative to the configuration file, not to the working directory.
  EXPECT_EQ(fs::path(config.calibration.file), (dir.path / "cal.toml").lexically_normal());
  const CalibrationChoice chosen = choose_calibration(config, "", false);
  ASSERT_TRUE(chosen.ok) << (chosen.errors.empty() ? "" : chosen.errors.front());
  EXPECT_EQ(config.estimator.calibration_id, file.calibration.id);
  EXPECT_NE(chosen.description.find(format_calibration_id(file.calibration.id)), std::string::npos);
  EXPECT_EQ(config.estimator.geometry.endpoints[1]->sensor_to_body[1], file.calibration.endpoints[1]->sensor_to_body[1]);
  EXPECT_EQ(config.estimator.sensor_calibration[0].gyro_g_sensitivity, file.calibration.sensors[0].gyro_g_sensitivity);

  UnitConfig other;
  const CalibrationChoice missing = choose_calibration(other, (dir.path / "absent.toml").string(), false);
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.errors.front().find("cannot be read"), std::string::npos);
}

}  // namespace
}  // namespace driftless::fw
