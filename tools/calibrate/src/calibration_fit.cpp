#include "driftless/calibrate/calibration_fit.hpp"

#include <cmath>
#include <numbers>

#include "accel_fit.hpp"
#include "driftless/estimator/geometry.hpp"
#include "fit_common.hpp"
#include "gyro_fit.hpp"

namespace driftless::cal {

CalibrationFit fit_calibration(const ProcedureData& data, const est::EstimatorConfig& config,
                               const ProcedureSettings& settings) {
  CalibrationFit fit;
  est::Geometry nominal = config.geometry;
  nominal.endpoints = {};
  const double latitude_rad = settings.latitude_deg * std::numbers::pi / 180.0;
  for (int sensor = 0; sensor < est::kSensorCount; ++sensor) {
    const auto i = static_cast<std::size_t>(sensor);
    SensorFitSetup setup;
    setup.sensor = sensor;
    setup.servo_axis = nominal.axis[i];
    setup.end_angle_rad = data.end_angle_rad[i];
    for (int e = 0; e < 2; ++e) setup.nominal_end[e] = est::sensor_to_body<double>(nominal, sensor, setup.end_angle_rad[e]);
    setup.runs = data.runs;
    setup.window_s = settings.window_s;
    setup.knot_spacing_s = settings.bias_knot_spacing_s;
    setup.gravity_mps2 = normal_gravity_mps2(latitude_rad);
    setup.latitude_rad = latitude_rad;
    setup.landing_sigma_rad = settings.servo_repeatability_deg * std::numbers::pi / 180.0 / std::sqrt(3.0);

    std::vector<Window> rest, all;
    for (const Window& w : data.windows) {
      if (w.sensor != sensor) continue;
      all.push_back(w);
      if (w.kind == WindowKind::rest) rest.push_back(w);
    }
    const AccelFit accel = fit_accelerometer(setup, rest, config.accel.noise_density[i], config.accel.bias_random_walk[i],
                                             config.accel.initial_sigma);
    const GyroFit gyro = fit_gyro(setup, accel, all, config.gyro.noise_density[i], config.gyro.bias_random_walk[i],
                                  config.gyro.initial_sigma);

    est::SensorCalibration& c = fit.file.calibration.sensors[i];
    c.accel_scale_misalignment = accel.scale_misalignment;
    c.gyro_scale_misalignment = gyro.scale_misalignment;
    c.gyro_g_sensitivity = gyro.g_sensitivity;
    est::EndpointCalibration ends;
    ends.angle_rad = setup.end_angle_rad;
    ends.sensor_to_body = gyro.end_rotation;
    fit.file.calibration.endpoints[i] = ends;
    fit.file.calibration.landing_sigma_rad[i] = accel.landing_sigma_rad;

    fw::SensorCalibrationSigma& sigma = fit.file.sigma[i];
    sigma.accel_scale_misalignment = accel.scale_sigma;
    sigma.gyro_scale_misalignment = gyro.scale_sigma;
    sigma.gyro_g_sensitivity = gyro.g_sensitivity_sigma;
    for (int e = 0; e < 2; ++e) {
      fit.file.endpoint_sigma[i].rotation_rad[static_cast<std::size_t>(e)] =
          gyro.end_covariance.block<3, 3>(3 * e, 3 * e).diagonal().cwiseSqrt();
      fit.report[i].end_error_rad[static_cast<std::size_t>(e)] =
          rotation_log(gyro.end_rotation[e] * setup.nominal_end[e].transpose());
    }
    fit.file.residuals.accel_rest_rms_mps2[i] = accel.rest_rms_mps2;
    fit.file.residuals.gyro_rest_rms_radps[i] = gyro.rest_rms_radps;
    fit.file.residuals.gyro_swing_rms_radps[i] = gyro.swing_rms_radps;
    fit.file.residuals.rest_windows[i] = gyro.rest_windows;
    fit.file.residuals.swing_windows[i] = gyro.swing_windows;
    fit.report[i].accel_variance_factor = accel.variance_factor;
    fit.report[i].gyro_variance_factor = gyro.variance_factor;
    fit.report[i].landing_sigma_rad = accel.landing_sigma_rad;
    fit.report[i].accel_rejected = accel.rejected;
    fit.report[i].gyro_rejected = gyro.rejected;
  }
  fit.file.calibration.id = est::calibration_id(fit.file.calibration);
  fit.file.latitude_deg = settings.latitude_deg;
  fit.file.table_rate_dps = settings.table_rate_dps;
  return fit;
}

}  // namespace driftless::cal
