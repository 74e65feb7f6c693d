#include "driftless/estimator/geometry.hpp"

#include <cmath>

namespace driftless::est {

template <typename Scalar>
Mat3T<Scalar> rotation_about(const Vec3T<Scalar>& u, Scalar angle_rad) {
  const Scalar c = std::cos(angle_rad);
  const Scalar s = std::sin(angle_rad);
  Mat3T<Scalar> cross;
  cross << Scalar(0), -u.z(), u.y(), u.z(), Scalar(0), -u.x(), -u.y(), u.x(), Scalar(0);
  return c * Mat3T<Scalar>::Identity() + s * cross + (Scalar(1) - c) * (u * u.transpose());
}

template <typename Scalar>
Mat3T<Scalar> sensor_to_body(const Geometry& geometry, int sensor, Scalar angle_rad) {
  const auto i = static_cast<std::size_t>(sensor);
  const Vec3T<Scalar> axis = geometry.axis[i].cast<Scalar>();
  if (!geometry.endpoints[i]) return rotation_about<Scalar>(axis, angle_rad) * geometry.mounting[i].cast<Scalar>();
  const EndpointCalibration& ends = *geometry.endpoints[i];
  const auto end = static_cast<std::size_t>(angle_rad >= Scalar(0) ? kPlusEnd : kMinusEnd);
  const Scalar offset = angle_rad - static_cast<Scalar>(ends.angle_rad[end]);
  return rotation_about<Scalar>(axis, offset) * ends.sensor_to_body[end].cast<Scalar>();
}

template Mat3T<double> rotation_about<double>(const Vec3T<double>&, double);
template Mat3T<float> rotation_about<float>(const Vec3T<float>&, float);
template Mat3T<double> sensor_to_body<double>(const Geometry&, int, double);
template Mat3T<float> sensor_to_body<float>(const Geometry&, int, float);

}  // namespace driftless::est
