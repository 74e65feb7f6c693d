#include "driftless/sim_board/filter_bias_truth.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "driftless/estimator/geometry.hpp"

namespace driftless::simboard {

Eigen::Vector3d scored_rate(const sim::TruthSample& t, std::size_t k) {
  return t.omega_s_radps[k] - t.vibration_rate_s_radps[k];
}
Eigen::Vector3d scored_force(const sim::TruthSample& t, std::size_t k) {
  return t.specific_force_s_mps2[k] - t.vibration_force_s_mps2[k];
}

est::Calibration truth_calibration(const sim::UnitCalibrationTruth& truth, const EndAngles& angle_rad,
                                   const EndAngles& true_angle_rad) {
  est::Calibration c;
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const sim::SensorCalibrationTruth& t = truth.sensor[k];
    est::PhysicalSensorParameters p;
    p.accel_scale_misalignment = t.accel_scale_misalignment;
    p.gyro_scale_misalignment = t.gyro_scale_misalignment;
    p.gyro_g_sensitivity = t.g_sensitivity;
    for (std::size_t e = 0; e < 2; ++e) {
      p.endpoints.angle_rad[e] = angle_rad[k][e];
      p.endpoints.sensor_to_body[e] = Eigen::AngleAxisd(true_angle_rad[k][e], t.servo_axis_b).toRotationMatrix() * t.mounting;
    }
    est::set_in_symmetric_gauge(p, i, c);
  }
  c.id = est::calibration_id(c);
  return c;
}

est::Calibration true_calibration(const sim::UnitCalibrationTruth& truth) {
  EndAngles settled{};
  for (std::size_t k = 0; k < 2; ++k) settled[k] = truth.sensor[k].settled_angle_rad;
  return truth_calibration(truth, settled, settled);
}

FilterBiasTruth::FilterBiasTruth(const est::EstimatorConfig& firmware, const sim::UnitCalibrationTruth& unit)
    : unit_(unit),
      firmware_(firmware),
      at_true_angles_(firmware),
      landing_estimates_(est::landing_sigma_in_use(firmware) != std::array<double, 2>{0.0, 0.0}) {
  est::EstimatorConfig truly_calibrated = firmware;
  est::apply_calibration(true_calibration(unit), truly_calibrated);
  at_true_angles_.geometry = truly_calibrated.geometry;
}

FilterBias filter_bias(const est::EstimatorConfig& config, const sim::UnitCalibrationTruth& unit,
                       const std::array<double, 2>& angle_rad, const sim::TruthSample& tr) {
  FilterBias b;
  for (std::size_t k = 0; k < 2; ++k) {
    const est::SensorCorrectionT<double> c = est::sensor_correction<double>(config.sensor_calibration[k]);
    const sim::SensorCalibrationTruth& t = unit.sensor[k];
    const Eigen::Vector3d accel = c.accel_inverse * (t.accel_scale_misalignment * scored_force(tr, k) + tr.accel_bias_mps2[k]);
    // The true gyro bias holds G·f_S with the vibration in f_S; take that part out with the rest.
    const Eigen::Vector3d gyro_bias = tr.gyro_bias_radps[k] - t.g_sensitivity * tr.vibration_force_s_mps2[k];
    const Eigen::Vector3d gyro = c.gyro_inverse * (t.gyro_scale_misalignment * scored_rate(tr, k) + gyro_bias) -
                                 c.gyro_g_compensation * accel;
    const Eigen::Matrix3d to_body = est::sensor_to_body<double>(config.geometry, static_cast<int>(k), angle_rad[k]);
    b.gyro[k] = gyro - to_body.transpose() * (tr.omega_b_radps - tr.vibration_rate_b_radps);
    b.accel[k] = accel - to_body.transpose() * (tr.specific_force_b_mps2 - tr.vibration_force_b_mps2);
  }
  return b;
}

FilterBias FilterBiasTruth::at(const sim::TruthSample& tr, const std::array<double, 2>& commanded_rad) const {
  if (landing_estimates_) return filter_bias(at_true_angles_, unit_, {tr.theta_rad[0], tr.theta_rad[1]}, tr);
  return filter_bias(firmware_, unit_, commanded_rad, tr);
}

std::optional<FilterBias> FilterBiasTruth::at(const sim::TruthSample& tr) const {
  constexpr double kAtAnEnd_rad = std::numbers::pi / 180.0;
  std::array<double, 2> commanded{};
  for (std::size_t k = 0; k < 2; ++k) {
    const sim::SensorCalibrationTruth& t = unit_.sensor[k];
    const std::size_t end = std::abs(tr.theta_rad[k] - t.settled_angle_rad[0]) <= std::abs(tr.theta_rad[k] - t.settled_angle_rad[1]) ? 0 : 1;
    // A servo still moving puts its own rate into ω_S, which no filter holds (the model's servo
    // comes to rest at exactly zero rate).
    if (std::abs(tr.theta_rad[k] - t.settled_angle_rad[end]) > kAtAnEnd_rad || std::abs(tr.theta_rate_radps[k]) > 1e-9) {
      return std::nullopt;
    }
    commanded[k] = t.commanded_angle_rad[end];
  }
  return at(tr, commanded);
}

}  // namespace driftless::simboard
