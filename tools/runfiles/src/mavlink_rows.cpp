#include "driftless/runfiles/mavlink_rows.hpp"

#include <cmath>
#include <limits>

namespace driftless::run {
namespace {

Vec3 widen(const std::array<float, 3>& v) {
  return {static_cast<double>(v[0]), static_cast<double>(v[1]), static_cast<double>(v[2])};
}

template <typename Scalar>
Vec3 to_array(const Eigen::Matrix<Scalar, 3, 1>& v) {
  return {static_cast<double>(v.x()), static_cast<double>(v.y()), static_cast<double>(v.z())};
}

Eigen::Vector3d to_vector(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

StatusRow status_row(const mav::msg::DriftlessStatus& m) {
  StatusRow row;
  row.t_s = seconds_from_usec(m.time_usec);
  row.schedule_state = m.schedule_state;
  row.output_flags = m.output_flags;
  row.calibration_id = m.calibration_id;
  row.rotation_enabled = m.rotation_enabled != 0;
  row.servos_held_out = m.servos_held_out;
  row.gyro_updates = m.gyro_updates;
  row.accel_updates = m.accel_updates;
  row.gyro_rejected_updates = m.gyro_rejected_updates;
  row.accel_rejected_updates = m.accel_rejected_updates;
  row.pairing_drops = m.pairing_drops;
  row.tx_frames_dropped = m.tx_frames_dropped;
  row.i2c_errors = m.i2c_errors;
  row.sensor_resets = m.sensor_resets;
  row.data_ready_timeouts = m.data_ready_timeouts;
  row.data_ready_spurious = m.data_ready_spurious;
  row.clock_steps = m.clock_steps;
  row.samples_timed_by_read = m.samples_timed_by_read;
  return row;
}

RawRow raw_row(const mav::msg::DriftlessRawSample& m) {
  RawRow row;
  row.t_s = seconds_from_usec(m.time_usec);
  row.command_rad = {static_cast<double>(m.cmd_angle1), static_cast<double>(m.cmd_angle2)};
  row.gyro_radps = {widen(m.gyro1), widen(m.gyro2)};
  row.accel_mps2 = {widen(m.accel1), widen(m.accel2)};
  row.temp_c = {static_cast<double>(m.temp1), static_cast<double>(m.temp2)};
  row.sensor2_offset_s = static_cast<double>(m.sensor2_offset) / 1e6;
  // Exactly one sensor fresh: the unit ran on it alone, and the other's zeros are no reading.
  using F = mav::DriftlessSampleFlags;
  const bool fresh1 = (m.flags & static_cast<std::uint16_t>(F::gyro1_fresh)) != 0;
  const bool fresh2 = (m.flags & static_cast<std::uint16_t>(F::gyro2_fresh)) != 0;
  if (fresh1 != fresh2) {
    const std::size_t missing = fresh1 ? 1 : 0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    row.gyro_radps[missing] = {nan, nan, nan};
    row.accel_mps2[missing] = {nan, nan, nan};
    row.temp_c[missing] = nan;
  }
  return row;
}

int single_sensor(const RawRow& row) {
  const bool missing1 = std::isnan(row.gyro_radps[0][0]);
  const bool missing2 = std::isnan(row.gyro_radps[1][0]);
  if (missing1 == missing2) return -1;
  return missing1 ? 1 : 0;
}

BiasRow bias_row(const mav::msg::DriftlessBias& m) {
  BiasRow row;
  row.t_s = seconds_from_usec(m.time_usec);
  row.gyro_bias_radps = {widen(m.gyro_bias1), widen(m.gyro_bias2)};
  row.accel_bias_mps2 = {widen(m.accel_bias1), widen(m.accel_bias2)};
  row.gyro_sigma_radps = {widen(m.gyro_bias1_sigma), widen(m.gyro_bias2_sigma)};
  row.accel_sigma_mps2 = {widen(m.accel_bias1_sigma), widen(m.accel_bias2_sigma)};
  return row;
}

CorrectedRow corrected_row(const mav::msg::HighresImu& m, std::uint16_t flags) {
  CorrectedRow row;
  row.t_s = seconds_from_usec(m.time_usec);
  row.gyro_radps = widen({m.xgyro, m.ygyro, m.zgyro});
  row.accel_mps2 = widen({m.xacc, m.yacc, m.zacc});
  row.flags = flags;
  return row;
}

est::DualImuSample estimator_input(const RawRow& row) {
  est::DualImuSample s;
  s.t_s = row.t_s;
  for (std::size_t i = 0; i < 2; ++i) {
    s.command_rad[i] = row.command_rad[i];
    s.gyro_radps[i] = to_vector(row.gyro_radps[i]);
    s.accel_mps2[i] = to_vector(row.accel_mps2[i]);
    s.temp_c[i] = row.temp_c[i];
  }
  s.sensor2_offset_s = row.sensor2_offset_s;
  return s;
}

template <typename Scalar>
CorrectedRow corrected_row(const est::EstimatorOutputT<Scalar>& out) {
  CorrectedRow row;
  row.t_s = out.t_s;
  row.gyro_radps = to_array(out.gyro_radps);
  row.accel_mps2 = to_array(out.accel_mps2);
  row.flags = out.flags;
  return row;
}

template <typename Scalar>
BiasRow bias_row(double t_s, const est::Estimator<Scalar>& estimator) {
  BiasRow row;
  row.t_s = t_s;
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    row.gyro_bias_radps[k] = to_array(estimator.gyro_filter().bias(i));
    row.accel_bias_mps2[k] = to_array(estimator.accel_filter().bias(i));
    row.gyro_sigma_radps[k] = to_array(estimator.gyro_filter().sigma(i));
    row.accel_sigma_mps2[k] = to_array(estimator.accel_filter().sigma(i));
  }
  return row;
}

template CorrectedRow corrected_row(const est::EstimatorOutputT<double>&);
template CorrectedRow corrected_row(const est::EstimatorOutputT<float>&);
template BiasRow bias_row(double, const est::Estimator<double>&);
template BiasRow bias_row(double, const est::Estimator<float>&);

}  // namespace driftless::run
