#pragma once
// Everything the estimator needs to know about the unit, in SI units. Field names are the
// configuration file's keys, so a validation error names exactly what the user must fix.
#include <string>
#include <vector>

#include "driftless/estimator/bias_filter.hpp"
#include "driftless/estimator/calibration.hpp"
#include "driftless/estimator/geometry.hpp"
#include "driftless/estimator/noise_tuner.hpp"
#include "driftless/estimator/schedule.hpp"
#include "driftless/estimator/step_detector.hpp"

namespace driftless::est {

struct EstimatorConfig {
  double sample_rate_hz = 200.0;
  Geometry geometry;
  ScheduleConfig schedule;
  BiasFilterConfig gyro;  // rad/s
  BiasFilterConfig accel{.noise_density{3.92e-3, 3.92e-3},
                         .bias_random_walk{1.4e-4, 1.4e-4},
                         .bias_correlation_time_s = 0.0,
                         .initial_sigma = 1.0,
                         .gate_chi2 = 16.27,
                         .max_consecutive_rejections = 200,
                         .recovery_sigma = 0.05,
                         // ±35/±60 mg over 0…70 °C (datasheet): ≤ 6.5e-3 m/s²/°C, and the
                         // quadratic term's slope change over a warm-up spread over an hour.
                         .temperature_coefficient_sigma = 6.5e-3,
                         .temperature_coefficient_walk = 7e-5};
  // Scale/misalignment and g-sensitivity per sensor, applied before de-rotation (nominal until a
  // calibration is loaded; its end-point rotations live in `geometry`).
  std::array<SensorCalibration, kSensorCount> sensor_calibration{};
  std::uint32_t calibration_id = 0;  // 0: uncalibrated
  // The later sensor of each pair is interpolated back to the earlier one's instant (with
  // DualImuSample::sensor2_offset_s) before the two are differenced and combined: under turns and
  // vibration readings milliseconds apart differ by more than the sensors' noise (docs/results.md,
  // "Sample instants"). The firmware's pairing follows it (SamplePairer).
  bool align_sample_instants = true;
  // A bias step (a shock) seen in each filter's innovations: flagged (output_flags::bias_step).
  StepDetectorConfig step_detector;
  // The white-noise densities found in the data (NoiseTuner) replace gyro.noise_density and
  // accel.noise_density once enough of it is seen; the configured values are the start.
  NoiseTuningConfig noise_tuning;
};

// The landing σ of each servo the accelerometer filter runs with: 0 for both unless both servos'
// end points are calibrated and geometry.landing_sigma_rad > 0; then the σ the calibration
// measured for that servo, or geometry.landing_sigma_rad where it measured none. The σ describes
// the scatter about a measured end point; an uncalibrated servo is off by its ±1–3° accuracy,
// which no per-move prior of 0.1° can cover.
std::array<double, kSensorCount> landing_sigma_in_use(const EstimatorConfig& config);

// Loads a calibration into a configuration: per-sensor corrections, end-point rotations, id.
void apply_calibration(const Calibration& calibration, EstimatorConfig& config);

struct ConfigError {
  std::string field;
  std::string message;
};

// Checks every field; an empty result means the configuration is usable.
std::vector<ConfigError> validate(const EstimatorConfig& config);

// Rank of the measurement matrices H = [R1, −R2] stacked over the four schedule states:
// 6 when every bias is observable.
int observability_rank(const Geometry& geometry, double amplitude_rad);

}  // namespace driftless::est
