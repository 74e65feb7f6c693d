#include "driftless/estimator/calibration.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <bit>
#include <cstring>

namespace driftless::est {
namespace {

void hash_double(std::uint32_t& h, double v) {
  if (v == 0.0) v = 0.0;  // −0 and +0 are the same parameter (a text file may not keep the sign)
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int byte = 0; byte < 8; ++byte) fnv1a_add(h, static_cast<std::uint8_t>((bits >> (8 * byte)) & 0xffu));
}

void hash_matrix(std::uint32_t& h, const Eigen::Matrix3d& m) {
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) hash_double(h, m(row, col));
}

}  // namespace

template <typename Scalar>
SensorCorrectionT<Scalar> sensor_correction(const SensorCalibration& calibration) {
  SensorCorrectionT<Scalar> c;
  const Eigen::Matrix3d gyro_inverse = calibration.gyro_scale_misalignment.inverse();
  c.accel_inverse = calibration.accel_scale_misalignment.inverse().cast<Scalar>();
  c.gyro_inverse = gyro_inverse.cast<Scalar>();
  c.gyro_g_compensation = (gyro_inverse * calibration.gyro_g_sensitivity).cast<Scalar>();
  return c;
}

void set_in_symmetric_gauge(const PhysicalSensorParameters& physical, int sensor, Calibration& calibration) {
  const auto i = static_cast<std::size_t>(sensor);
  const Eigen::Matrix3d& c = physical.accel_scale_misalignment;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(c * c.transpose());
  const Eigen::Matrix3d symmetric =
      eigen.eigenvectors() * eigen.eigenvalues().cwiseSqrt().asDiagonal() * eigen.eigenvectors().transpose();
  const Eigen::Matrix3d q = symmetric.inverse() * c;  // orthogonal: C_a = S·Q
  SensorCalibration& out = calibration.sensors[i];
  out.accel_scale_misalignment = symmetric;
  out.gyro_scale_misalignment = physical.gyro_scale_misalignment * q.transpose();
  out.gyro_g_sensitivity = physical.gyro_g_sensitivity * q.transpose();
  EndpointCalibration ends = physical.endpoints;
  for (Eigen::Matrix3d& r : ends.sensor_to_body) r = r * q.transpose();
  calibration.endpoints[i] = ends;
}

std::uint32_t calibration_id(const Calibration& calibration) {
  std::uint32_t h = kFnv1aOffset;
  for (const SensorCalibration& s : calibration.sensors) {
    hash_matrix(h, s.accel_scale_misalignment);
    hash_matrix(h, s.gyro_scale_misalignment);
    hash_matrix(h, s.gyro_g_sensitivity);
  }
  for (const auto& ends : calibration.endpoints) {
    fnv1a_add(h, ends ? 1u : 0u);
    if (!ends) continue;
    for (std::size_t end = 0; end < 2; ++end) {
      hash_double(h, ends->angle_rad[end]);
      hash_matrix(h, ends->sensor_to_body[end]);
    }
  }
  // Only when present, so a file written before the field existed keeps its id.
  for (const auto& sigma : calibration.landing_sigma_rad) {
    if (sigma) hash_double(h, *sigma);
  }
  return h == 0 ? 1u : h;  // 0 means "uncalibrated" on the wire
}

template SensorCorrectionT<double> sensor_correction<double>(const SensorCalibration&);
template SensorCorrectionT<float> sensor_correction<float>(const SensorCalibration&);

}  // namespace driftless::est
