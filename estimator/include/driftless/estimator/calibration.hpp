#pragma once
// What driftless-calibrate measures and the estimator applies before the difference signal.
// Sensor i's model, with f_S and ω_S the true inputs in S_i:
//   accel  m_a = C_a · f_S + b_a
//   gyro   m_g = C_g · ω_S + b_g + G · f_S
// and, per servo, the sensor-to-body rotation actually reached at each end of its travel
// (EndpointCalibration, geometry.hpp). Biases are not calibration output: the filter owns them.
//
// A rotation of the chip on its horn and a rotation of the horn look the same in the data, so
// C_a is fixed in the symmetric gauge (C_a = C_aᵀ, the polar factor of C_a·R_eᵀ) and the end-point
// rotations carry the rest; C_g and G are expressed in that same sensor frame.
#include <array>
#include <cstdint>
#include <optional>

#include "driftless/estimator/geometry.hpp"
#include "driftless/estimator/types.hpp"

namespace driftless::est {

struct SensorCalibration {
  Eigen::Matrix3d accel_scale_misalignment = Eigen::Matrix3d::Identity();  // C_a
  Eigen::Matrix3d gyro_scale_misalignment = Eigen::Matrix3d::Identity();   // C_g
  Eigen::Matrix3d gyro_g_sensitivity = Eigen::Matrix3d::Zero();            // G, (rad/s) per (m/s²) = s
};

struct Calibration {
  std::uint32_t id = 0;  // 0: uncalibrated
  std::array<SensorCalibration, kSensorCount> sensors{};
  std::array<std::optional<EndpointCalibration>, kSensorCount> endpoints{};
  // Each servo's per-move landing spread (one σ, rad) as the fit measured it; absent in files
  // written before the fit reported it.
  std::array<std::optional<double>, kSensorCount> landing_sigma_rad{};
};

// The corrections as the estimator applies them per sample: f = K_a·m_a, ω = K_g·m_g − (K_g·G)·f.
// The filter's biases are then K_a·b_a and K_g·b_g (minus the constant K_g·G·K_a·b_a).
template <typename Scalar>
struct SensorCorrectionT {
  Mat3T<Scalar> accel_inverse = Mat3T<Scalar>::Identity();       // K_a = C_a⁻¹
  Mat3T<Scalar> gyro_inverse = Mat3T<Scalar>::Identity();        // K_g = C_g⁻¹
  Mat3T<Scalar> gyro_g_compensation = Mat3T<Scalar>::Zero();     // K_g·G
};

template <typename Scalar>
SensorCorrectionT<Scalar> sensor_correction(const SensorCalibration& calibration);

// A sensor's physical parameters, as a simulator knows them: C_a, C_g, G in the chip's own frame
// and the rotations R_e its servo really reaches (at the de-rotation angles angle_rad).
struct PhysicalSensorParameters {
  Eigen::Matrix3d accel_scale_misalignment = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d gyro_scale_misalignment = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d gyro_g_sensitivity = Eigen::Matrix3d::Zero();
  EndpointCalibration endpoints;
};

// The same sensor in the symmetric gauge: with C_a = S·Q (S symmetric, Q a rotation), the data see
// S·(R_e·Qᵀ)ᵀ, so S, R_e·Qᵀ, C_g·Qᵀ and G·Qᵀ are what a fit can find. `sensor` selects which
// entry of `calibration` is written; the id is left for the caller to compute.
void set_in_symmetric_gauge(const PhysicalSensorParameters& physical, int sensor, Calibration& calibration);

// 32-bit FNV-1a, one byte at a time: behind calibration_id() and the calibration file's content check.
inline constexpr std::uint32_t kFnv1aOffset = 2166136261u;
constexpr void fnv1a_add(std::uint32_t& h, std::uint8_t byte) {
  h ^= byte;
  h *= 16777619u;
}

// A 32-bit FNV-1a over the parameters' bit patterns: the identifier the stream reports. Never 0.
std::uint32_t calibration_id(const Calibration& calibration);

}  // namespace driftless::est
