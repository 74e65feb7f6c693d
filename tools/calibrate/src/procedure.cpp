#include "driftless/calibrate/procedure.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace driftless::cal {
namespace {

constexpr double kEarthRate_radps = 7.292115e-5;          // WGS-84 ω_ie
constexpr double kEquatorialGravity_mps2 = 9.7803253359;  // WGS-84 γ_e
constexpr double kSomiglianaK = 0.00193185265241;
constexpr double kFirstEccentricitySquared = 0.00669437999013;

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

const std::array<Orientation, kOrientationCount>& procedure_orientations() {
  static const std::array<Orientation, kOrientationCount> orientations{{
      {"+z up", "+z", 0.0, 0.0, 0.0},
      {"-z up", "-z", 180.0, 0.0, 0.0},
      {"+x up", "+x", 0.0, -90.0, 0.0},
      {"-x up", "-x", 0.0, 90.0, 0.0},
      {"+y up", "+y", 90.0, 0.0, 0.0},
      {"-y up", "-y", -90.0, 0.0, 0.0},
  }};
  return orientations;
}

Eigen::Matrix3d body_to_nav(int orientation) {
  const Orientation& o = procedure_orientations()[static_cast<std::size_t>(orientation)];
  return (Eigen::AngleAxisd(radians(o.yaw_deg), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(radians(o.pitch_deg), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(radians(o.roll_deg), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d up_in_body(int orientation) {
  const Eigen::Vector3d up = body_to_nav(orientation).transpose() * Eigen::Vector3d::UnitZ();
  return up.array().round().matrix();  // exact ±1: the attitudes are quarter turns
}

double normal_gravity_mps2(double latitude_rad) {
  const double s2 = std::sin(latitude_rad) * std::sin(latitude_rad);
  return kEquatorialGravity_mps2 * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kFirstEccentricitySquared * s2);
}

Eigen::Vector3d earth_rate_in_body(int orientation, double latitude_rad, double table_angle_rad) {
  const Eigen::Vector3d earth_n(0.0, kEarthRate_radps * std::cos(latitude_rad), kEarthRate_radps * std::sin(latitude_rad));
  const Eigen::Matrix3d table = Eigen::AngleAxisd(table_angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return (table * body_to_nav(orientation)).transpose() * earth_n;
}

}  // namespace driftless::cal
