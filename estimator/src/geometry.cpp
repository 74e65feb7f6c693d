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
SensorToBody<Scalar>::SensorToBody(const Geometry& geometry) {
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    axis_[i] = geometry.axis[i].cast<Scalar>();
    mounting_[i] = geometry.mounting[i].cast<Scalar>();
    if (const std::optional<EndpointCalibration>& ends = geometry.endpoints[i]) {
      ends_[i] = Ends{{static_cast<Scalar>(ends->angle_rad[0]), static_cast<Scalar>(ends->angle_rad[1])},
                      {ends->sensor_to_body[0].cast<Scalar>(), ends->sensor_to_body[1].cast<Scalar>()}};
    }
  }
}

template <typename Scalar>
Mat3T<Scalar> SensorToBody<Scalar>::at(int sensor, Scalar angle_rad) const {
  const auto i = static_cast<std::size_t>(sensor);
  if (!ends_[i]) return rotation_about<Scalar>(axis_[i], angle_rad) * mounting_[i];
  const auto end = static_cast<std::size_t>(angle_rad >= Scalar(0) ? kPlusEnd : kMinusEnd);
  const Scalar offset = angle_rad - ends_[i]->angle_rad[end];
  return rotation_about<Scalar>(axis_[i], offset) * ends_[i]->sensor_to_body[end];
}

template <typename Scalar>
Mat3T<Scalar> sensor_to_body(const Geometry& geometry, int sensor, Scalar angle_rad) {
  return SensorToBody<Scalar>(geometry).at(sensor, angle_rad);
}

template class SensorToBody<double>;
template class SensorToBody<float>;
template Mat3T<double> rotation_about<double>(const Vec3T<double>&, double);
template Mat3T<float> rotation_about<float>(const Vec3T<float>&, float);
template Mat3T<double> sensor_to_body<double>(const Geometry&, int, double);
template Mat3T<float> sensor_to_body<float>(const Geometry&, int, float);

}  // namespace driftless::est
