#pragma once
// The unit's geometry: servo i turns sensor frame S_i about a fixed unit axis u_i (in body
// frame B) by angle θ_i, right-hand rule. R_i(θ) = Rot(u_i, θ) · M_i maps S_i coordinates to B;
// M_i is the mounting rotation at θ = 0. A calibration replaces the nominal R_i at the two ends of
// the travel by the rotations measured there (see calibration.hpp).
#include <array>
#include <optional>

#include "driftless/estimator/types.hpp"

namespace driftless::est {

// Index 0: the end at −amplitude; 1: the end at +amplitude.
inline constexpr int kMinusEnd = 0;
inline constexpr int kPlusEnd = 1;

// The sensor-to-body rotation a servo really reaches at each end of its travel.
struct EndpointCalibration {
  // The de-rotation angle in use while the end point was measured (the applied pulse's angle).
  // At another angle the measured rotation is turned about the nominal axis by the difference,
  // so a change of pulse resolution is still followed.
  std::array<double, 2> angle_rad{-1.5707963267948966, 1.5707963267948966};
  std::array<Eigen::Matrix3d, 2> sensor_to_body{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
};

struct Geometry {
  std::array<Eigen::Vector3d, kSensorCount> axis{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()};
  std::array<Eigen::Matrix3d, kSensorCount> mounting{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  std::array<std::optional<EndpointCalibration>, kSensorCount> endpoints{};  // empty: nominal
  // σ of where a servo comes to rest about its axis, afresh on every move (its repeatability;
  // backlash that depends on the approach adds to it). > 0, with both servos' end points
  // calibrated: the accelerometer filter estimates each landing and both signals are de-rotated
  // with it; 0 (or uncalibrated end points): the end points are taken as exact.
  // Default 0.115°: a hobby servo's ±0.2° repeatability as a uniform spread (0.2°/√3).
  double landing_sigma_rad = 0.115 * 3.14159265358979323846 / 180.0;
  // What the calibration measured for each servo (Calibration::landing_sigma_rad); where present
  // it replaces landing_sigma_rad > 0 for that servo.
  std::array<std::optional<double>, kSensorCount> measured_landing_sigma_rad{};
  // With landing estimates: the gyro difference also observes the landings while the unit turns,
  // δ_i·(u_i × ω). The accelerometers cannot see a landing about the axis the specific force lies
  // along (servo 1's in level flight), the gyros can when the rate is not along it (flight gyro
  // 5.79 -> 5.28 °/h, docs/results.md, "Landings seen by the gyros").
  bool landing_from_gyro = true;
};

// Rot(u, θ), the rotation by θ about the unit axis u (right-hand rule; no mounting: sensor_to_body
// applies M): Rodrigues' formula written out, so float and double builds evaluate the same expression.
template <typename Scalar>
Mat3T<Scalar> rotation_about(const Vec3T<Scalar>& unit_axis, Scalar angle_rad);

// R_i(θ): nominal, or with calibrated end points Rot(u_i, θ − θ_e)·R_e for the end e on θ's side.
template <typename Scalar>
Mat3T<Scalar> sensor_to_body(const Geometry& geometry, int sensor, Scalar angle_rad);

// The geometry in the estimator's scalar, converted once: a float build evaluates R_i(θ) on
// every sample, and a Cortex-M4F converts each double of the Geometry in software (44 conversions
// a sample). at() is sensor_to_body() to the last bit: the same values, the same expression.
template <typename Scalar>
class SensorToBody {
 public:
  explicit SensorToBody(const Geometry& geometry);
  Mat3T<Scalar> at(int sensor, Scalar angle_rad) const;
  const Vec3T<Scalar>& axis(int sensor) const { return axis_[static_cast<std::size_t>(sensor)]; }

 private:
  struct Ends {
    std::array<Scalar, 2> angle_rad;
    std::array<Mat3T<Scalar>, 2> sensor_to_body;
  };
  std::array<Vec3T<Scalar>, kSensorCount> axis_;
  std::array<Mat3T<Scalar>, kSensorCount> mounting_;
  std::array<std::optional<Ends>, kSensorCount> ends_;
};

}  // namespace driftless::est
