#pragma once
// The calibration file driftless-calibrate writes and the firmware and driftless-replay load:
// TOML, versioned, with the fitted parameters, their one-sigma uncertainties and the fit
// residuals. SI units; every key's unit is in its name. A file that does not parse, names an
// unknown key, lacks a parameter or whose `id` does not match its parameters is refused with
// every problem listed, so a hand-edited or truncated file never loads half.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "driftless/estimator/calibration.hpp"
#include "driftless/firmware/config_file.hpp"
#include "driftless/firmware/unit_config.hpp"

namespace driftless::fw {

inline constexpr int kCalibrationFormatVersion = 1;

// One-sigma uncertainties from the fit, element by element.
struct SensorCalibrationSigma {
  Eigen::Matrix3d accel_scale_misalignment = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d gyro_scale_misalignment = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d gyro_g_sensitivity = Eigen::Matrix3d::Zero();
};

// Small-angle uncertainty of an end-point rotation, about the body axes (rad).
struct EndpointSigma {
  std::array<Eigen::Vector3d, 2> rotation_rad{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

// How well the model fits the data it was fitted to (RMS of the window-mean residuals).
struct CalibrationResiduals {
  std::array<double, 2> accel_rest_rms_mps2{};
  std::array<double, 2> gyro_rest_rms_radps{};
  std::array<double, 2> gyro_swing_rms_radps{};
  std::array<int, 2> rest_windows{};
  std::array<int, 2> swing_windows{};
};

struct CalibrationFile {
  est::Calibration calibration;  // calibration.id == est::calibration_id(calibration)
  std::array<SensorCalibrationSigma, 2> sigma{};
  std::array<EndpointSigma, 2> endpoint_sigma{};
  CalibrationResiduals residuals;
  // Provenance, for a person reading the file.
  std::string created_utc;                // "2026-12-14T05:12:00Z"
  std::string tool;                       // program and version that wrote it
  std::vector<std::string> recordings;    // what it was fitted to
  double latitude_deg = 0.0;
  double table_rate_dps = 0.0;
};

struct CalibrationLoad {
  std::optional<CalibrationFile> file;  // set only when there are no issues
  std::vector<ConfigIssue> issues;
};

CalibrationLoad load_calibration_file(const std::string& path);
CalibrationLoad load_calibration_text(const std::string& text, const std::string& source_name);

// The TOML text of `file`, numbers written so they read back bit for bit; `id` is recomputed.
std::string format_calibration_file(const CalibrationFile& file);
// Writes format_calibration_file() to `path`; false with `error` set when it cannot.
bool write_calibration_file(const std::string& path, const CalibrationFile& file, std::string& error);

// What a program runs with, decided the same way by the firmware and driftless-replay: the file
// given on the command line, else the one the configuration names; none only when allowed.
struct CalibrationChoice {
  bool ok = false;
  std::vector<std::string> errors;  // each a complete message; non-empty exactly when !ok
  std::string description;          // for the summary: "calibration 3fa9c2d1 (cal.toml, fitted …)" or "uncalibrated"
};
// On success the calibration is applied to config.estimator (per-sensor corrections, end-point
// rotations, id). `command_line_file` empty: use config.calibration.file.
CalibrationChoice choose_calibration(UnitConfig& config, const std::string& command_line_file, bool command_line_uncalibrated);

// "3fa9c2d1", the form the summary, status and file use.
std::string format_calibration_id(std::uint32_t id);

}  // namespace driftless::fw
