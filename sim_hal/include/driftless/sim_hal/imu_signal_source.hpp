#pragma once
// The seam between the simulated physics (world, servos, sensor error model) and the
// register-level chip models. A chip model asks for the analogue output of its sensing
// elements at each internal sample instant, then applies its own digital low-pass filter,
// decimation, quantization and saturation, as the real die does.
#include <Eigen/Core>
#include <optional>

#include "driftless/hal/clock.hpp"

namespace driftless::sim {

// What one IMU's sensing elements put out at one instant, in that sensor's own frame S_i:
// true input, every error term and white noise included; no DLPF, quantization or saturation.
struct ImuAnalog {
  Eigen::Vector3d gyro_radps;
  Eigen::Vector3d accel_mps2;
  double temp_c;
};

// The true input alone at the same instant, in S_i: what a perfect sensing element would put out.
struct ImuInput {
  Eigen::Vector3d gyro_radps;
  Eigen::Vector3d accel_mps2;
};

class ImuSignalSource {
 public:
  virtual ~ImuSignalSource() = default;
  // `sensor` is 0 or 1 (sensor 1 or 2 of the unit). `dt_s` is the chip's internal sampling
  // interval, so white noise of density N gets a per-sample standard deviation of N / sqrt(dt_s).
  virtual ImuAnalog sample(int sensor, hal::TimeNs t, double dt_s) = 0;
  // The true input at the instant of the last sample() of `sensor`, where the source knows it
  // apart from the errors (the physical world does; a scripted test signal does not). Ground
  // truth for benchmarks: the chip runs it through its own filter beside the real signal.
  virtual std::optional<ImuInput> true_input(int /*sensor*/) const { return std::nullopt; }
};

}  // namespace driftless::sim
