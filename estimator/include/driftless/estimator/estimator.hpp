#pragma once
// One DriftLess estimator step per dual-IMU sample: correct each sensor with its calibration
// (scale, misalignment, g-sensitivity), de-rotate both with their commanded angles (or the
// calibrated end-point rotations) plus the estimated landing errors, difference them, predict both bias filters every sample and update them only while
// both sensors are settled, then combine the corrected signals. The two chips sample at instants up
// to a period apart: the difference and the combined output are of readings brought to one
// instant. No heap, no I/O.
#include <array>
#include <cstdint>
#include <limits>

#include "driftless/estimator/bias_filter.hpp"
#include "driftless/estimator/estimator_config.hpp"
#include "driftless/estimator/noise_tuner.hpp"
#include "driftless/estimator/servo_watch.hpp"
#include "driftless/estimator/settle_tracker.hpp"

namespace driftless::est {

// One sample of both sensors, each in its own frame S_i, SI units.
template <typename Scalar>
struct DualImuSampleT {
  double t_s = 0.0;
  std::array<Scalar, kSensorCount> command_rad{};
  std::array<Vec3T<Scalar>, kSensorCount> gyro_radps{Vec3T<Scalar>::Zero(), Vec3T<Scalar>::Zero()};
  std::array<Vec3T<Scalar>, kSensorCount> accel_mps2{Vec3T<Scalar>::Zero(), Vec3T<Scalar>::Zero()};
  // Die temperature of each sensor, °C; NaN when the sample carries none (the filters then keep
  // the last ΔT). Used only by filters with temperature coefficients.
  std::array<Scalar, kSensorCount> temp_c{std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::quiet_NaN()};
  // Sensor 2's sampling instant minus sensor 1's (t_s is sensor 1's), s: the two chips run on
  // their own clocks and sample within a period of each other (the firmware pairs sensor 1 with the
  // sample sensor 2 takes next). 0 where it is not known (a recording made before it was carried).
  double sensor2_offset_s = 0.0;
};

// The same sample in another scalar type: a float estimator is fed what the double one is.
template <typename To, typename From>
DualImuSampleT<To> cast_sample(const DualImuSampleT<From>& s) {
  DualImuSampleT<To> out;
  out.t_s = s.t_s;
  out.sensor2_offset_s = s.sensor2_offset_s;
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    out.command_rad[i] = static_cast<To>(s.command_rad[i]);
    out.gyro_radps[i] = s.gyro_radps[i].template cast<To>();
    out.accel_mps2[i] = s.accel_mps2[i].template cast<To>();
    out.temp_c[i] = static_cast<To>(s.temp_c[i]);
  }
  return out;
}

// Bits of EstimatorOutput::flags; the stream and the CSV files carry them unchanged.
namespace output_flags {
inline constexpr std::uint16_t sensor1_used = 1u << 0;     // sensor 1 contributes to the combined output
inline constexpr std::uint16_t sensor2_used = 1u << 1;     // sensor 2 contributes
inline constexpr std::uint16_t filter_updated = 1u << 2;   // both settled: an update was attempted
inline constexpr std::uint16_t gyro_rejected = 1u << 3;    // gyro innovation failed the χ² gate
inline constexpr std::uint16_t accel_rejected = 1u << 4;   // accel innovation failed the χ² gate
inline constexpr std::uint16_t degraded = 1u << 5;         // no sensor settled (or only a held-out one), or only one delivered
inline constexpr std::uint16_t timing_anomaly = 1u << 6;   // sample interval non-positive or > 5× nominal
inline constexpr std::uint16_t filter_recovered = 1u << 7;  // covariance widened after a run of rejections
inline constexpr std::uint16_t servo_fault = 1u << 8;       // a servo turned uncommanded or rests far off: its sensor is out
inline constexpr std::uint16_t bias_step = 1u << 9;         // a filter's innovations carry a lasting mean: a bias stepped (StepDetector)
}  // namespace output_flags

// The longest interval between two samples over which the filter lets the biases wander; a longer
// one (or a non-finite time) is a damaged time stamp and is flagged as a timing anomaly only.
inline constexpr double kMaxPredictGapS = 3600.0;

template <typename Scalar>
struct EstimatorOutputT {
  double t_s = 0.0;
  Vec3T<Scalar> gyro_radps = Vec3T<Scalar>::Zero();  // combined, corrected, in B
  Vec3T<Scalar> accel_mps2 = Vec3T<Scalar>::Zero();
  std::array<Vec3T<Scalar>, kSensorCount> sensor_gyro_radps{Vec3T<Scalar>::Zero(), Vec3T<Scalar>::Zero()};  // each corrected, in B
  std::array<Vec3T<Scalar>, kSensorCount> sensor_accel_mps2{Vec3T<Scalar>::Zero(), Vec3T<Scalar>::Zero()};
  std::array<bool, kSensorCount> settled{};
  std::uint16_t flags = 0;
};

template <typename Scalar>
class Estimator {
 public:
  using Sample = DualImuSampleT<Scalar>;
  using Output = EstimatorOutputT<Scalar>;

  // `config` must have passed validate(); the caller reports the errors it returns.
  explicit Estimator(const EstimatorConfig& config);

  const Output& step(const Sample& sample);
  // Only `sensor` delivered this sample (the other stopped answering): both filters predict, none
  // updates, and the output is that sensor corrected with its current estimate, flagged degraded.
  // The other sensor's fields of `sample` are ignored.
  const Output& step_single(int sensor, const Sample& sample);
  // Forget the bias estimates and the settle history (a command from the laptop).
  void reset();

  const BiasFilter<Scalar>& gyro_filter() const { return gyro_; }
  const BiasFilter<Scalar>& accel_filter() const { return accel_; }
  const ServoWatch<Scalar>& servo_watch() const { return watch_; }
  const EstimatorConfig& config() const { return config_; }
  std::uint32_t timing_anomalies() const { return timing_anomalies_; }
  const StepDetector<Scalar>& gyro_step_detector() const { return gyro_step_; }
  const StepDetector<Scalar>& accel_step_detector() const { return accel_step_; }
  const NoiseTuner<Scalar>& gyro_noise_tuner() const { return gyro_tuner_; }
  const NoiseTuner<Scalar>& accel_noise_tuner() const { return accel_tuner_; }

 private:
  EstimatorConfig config_;
  double nominal_dt_s_;
  Scalar nominal_dt_;  // the same in the estimator's scalar, for what runs on every sample
  struct CorrectedSensor {
    Vec3T<Scalar> gyro;
    Vec3T<Scalar> accel;
  };
  CorrectedSensor correct(std::size_t sensor, const Sample& sample) const;

  std::array<SensorCorrectionT<Scalar>, kSensorCount> correction_;
  SensorToBody<Scalar> sensor_to_body_;
  SettleTracker settle_;
  BiasFilter<Scalar> gyro_;
  BiasFilter<Scalar> accel_;
  ServoWatch<Scalar> watch_;
  bool step_detection_;  // StepDetectorConfig::run_uncalibrated
  StepDetector<Scalar> gyro_step_;
  StepDetector<Scalar> accel_step_;
  NoiseTuner<Scalar> gyro_tuner_;
  NoiseTuner<Scalar> accel_tuner_;
  // R_i at the commanded angle without the landing estimate, which moves within a dwell as the
  // filter learns it: the tuners' difference must change only by noise. Cached per command.
  std::array<Scalar, kSensorCount> tuner_command_rad_{std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::quiet_NaN()};
  std::array<Mat3T<Scalar>, kSensorCount> tuner_rotation_{Mat3T<Scalar>::Identity(), Mat3T<Scalar>::Identity()};
  // Feeds one settled sample's difference and mean to a tuner; once it has an estimate, that
  // filter's measurement variance follows it.
  void tune_noise(NoiseTuner<Scalar>& tuner, BiasFilter<Scalar>& filter, const Vec3T<Scalar>& first, const Vec3T<Scalar>& second);
  void advance_time(double t_s);
  // Feeds one filter's update to its step detector; on a new alarm widens that filter (if
  // configured). Returns whether a step is seen now.
  bool look_for_step(StepDetector<Scalar>& detector, const BiasUpdateT<Scalar>& update, BiasFilter<Scalar>& filter);
  // The servo watch on a sample where both servos are at rest; a servo found turning settles again.
  void watch_servos(double t_s);
  // The settle state, and a fresh landing for every servo whose command changed.
  void follow_commands(double t_s, const std::array<Scalar, kSensorCount>& command_rad);
  void observe_temperature(int sensor, const Sample& sample);
  // R_i at the commanded angle plus the estimated landing error.
  Mat3T<Scalar> to_body(int sensor, Scalar command_rad) const;
  typename BiasFilter<Scalar>::LandingColumns landing_columns(const std::array<Vec3T<Scalar>, kSensorCount>& accel_b) const;
  // The gyro difference, biases removed, as a measurement of the landings (geometry.landing_from_gyro).
  void observe_landings_through_gyro(const std::array<Vec3T<Scalar>, kSensorCount>& gyro_b,
                                     const std::array<Mat3T<Scalar>, kSensorCount>& rotation);

  // Each sensor's previous corrected sample, in its own frame, at its own instant: the later of
  // the two sensors of a pair is interpolated back to the earlier one's instant, so that the
  // difference the filters see and the output are of one instant
  // (EstimatorConfig::align_sample_instants).
  struct HeldSample {
    bool valid = false;
    double t_s = 0.0;
    Scalar command_rad = 0;
    CorrectedSensor corrected{Vec3T<Scalar>::Zero(), Vec3T<Scalar>::Zero()};
  };
  std::array<HeldSample, kSensorCount> held_;
  void hold(std::size_t sensor, double t_s, Scalar command_rad, const CorrectedSensor& corrected);
  // Sensor `sensor`'s reading at `t_s`, between its held sample and `corrected` (taken at
  // `sensor_t_s`), or `corrected` itself when the held one cannot serve.
  CorrectedSensor at_instant(std::size_t sensor, double t_s, double sensor_t_s, Scalar command_rad,
                             const CorrectedSensor& corrected) const;

  bool has_previous_ = false;
  double previous_t_s_ = 0.0;
  std::uint32_t timing_anomalies_ = 0;
  Output out_;
};

extern template class Estimator<double>;
extern template class Estimator<float>;

using DualImuSample = DualImuSampleT<double>;
using EstimatorOutput = EstimatorOutputT<double>;

}  // namespace driftless::est
