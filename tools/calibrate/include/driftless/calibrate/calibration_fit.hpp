#pragma once
// The least-squares fit of the calibration parameters (est::Calibration) from the procedure's
// windows, per sensor: accelerometer first (C_a in the symmetric gauge, the end-point rotations,
// each servo dwell's landing), then the gyro (C_g, G) with the rotations, the accelerometer's
// result as their prior. Uncertainties come from the weighted normal
// equations (weights from the configured noise densities and the window length), scaled by the
// a-posteriori residual variance when the data scatter more than the configuration says.
#include <array>
#include <string>

#include "driftless/calibrate/procedure_data.hpp"
#include "driftless/estimator/estimator_config.hpp"
#include "driftless/firmware/calibration_file.hpp"

namespace driftless::cal {

struct SensorFitReport {
  std::array<Eigen::Vector3d, 2> end_error_rad{};  // rotation vector of R_e·R_e,nominalᵀ, body axes
  double accel_variance_factor = 1.0;
  double gyro_variance_factor = 1.0;
  double landing_sigma_rad = 0.0;  // the servo's per-move landing spread, as estimated
  int accel_rejected = 0;  // windows dropped as outliers
  int gyro_rejected = 0;
};

struct CalibrationFit {
  // calibration (with its id), sigmas, residuals, latitude and table rate; the caller adds the
  // provenance (created_utc, tool, recordings).
  fw::CalibrationFile file;
  std::array<SensorFitReport, 2> report{};
};

CalibrationFit fit_calibration(const ProcedureData& data, const est::EstimatorConfig& config,
                               const ProcedureSettings& settings);

// The readable summary driftless-calibrate prints: scale factors, misalignments, G, end-point
// errors with their one-sigma, and the residuals.
std::string format_fit_summary(const CalibrationFit& fit);

}  // namespace driftless::cal
