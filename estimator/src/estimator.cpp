#include "driftless/estimator/estimator.hpp"

#include <algorithm>
#include <cmath>

namespace driftless::est {
namespace {
// How long, in the detector's time constants, it waits after the gate's recovery: long enough for
// the servo watch to hold out a servo that came to rest far off (it takes up to 10 s).
constexpr double kStepHoldOffTimeConstants = 5.0;

double combined_density(const BiasFilterConfig& filter) {
  return std::hypot(filter.noise_density[0], filter.noise_density[1]);
}
}  // namespace

template <typename Scalar>
Estimator<Scalar>::Estimator(const EstimatorConfig& config)
    : config_(config),
      nominal_dt_s_(1.0 / config.sample_rate_hz),
      nominal_dt_(static_cast<Scalar>(nominal_dt_s_)),
      correction_{sensor_correction<Scalar>(config.sensor_calibration[0]), sensor_correction<Scalar>(config.sensor_calibration[1])},
      sensor_to_body_(config.geometry),
      settle_(config.schedule.settle_s),
      gyro_(config.gyro, nominal_dt_s_),
      accel_(config.accel, nominal_dt_s_, landing_sigma_in_use(config)),
      watch_(config.geometry, config.sample_rate_hz),
      step_detection_(config.calibration_id != 0 || config.step_detector.run_uncalibrated),
      gyro_step_(config.step_detector),
      accel_step_(config.step_detector),
      gyro_tuner_(config.noise_tuning, nominal_dt_s_, combined_density(config.gyro)),
      accel_tuner_(config.noise_tuning, nominal_dt_s_, combined_density(config.accel)) {}

template <typename Scalar>
void Estimator<Scalar>::tune_noise(NoiseTuner<Scalar>& tuner, BiasFilter<Scalar>& filter, const Vec3T<Scalar>& first,
                                   const Vec3T<Scalar>& second) {
  if (!tuner.add(first - second, Scalar(0.5) * (first + second)) || !tuner.tuned()) return;
  const double density = tuner.density();
  filter.set_measurement_variance(static_cast<Scalar>(density * density / nominal_dt_s_));
}

template <typename Scalar>
void Estimator<Scalar>::follow_commands(double t_s, const std::array<Scalar, kSensorCount>& command_rad) {
  out_.settled = settle_.update(t_s, {static_cast<double>(command_rad[0]), static_cast<double>(command_rad[1])});
  for (int i = 0; i < kSensorCount; ++i) {
    if (!settle_.commanded(i)) continue;
    accel_.renew_landing(i);
    watch_.commanded(i, settle_.commanded(1 - i));
  }
}

template <typename Scalar>
void Estimator<Scalar>::watch_servos(double t_s) {
  const Scalar gyro_sigma = gyro_.sigma(0).norm() + gyro_.sigma(1).norm();
  const Scalar accel_sigma = accel_.sigma(0).norm() + accel_.sigma(1).norm();
  const typename ServoWatch<Scalar>::Finding finding =
      watch_.observe(out_.sensor_gyro_radps[0] - out_.sensor_gyro_radps[1], out_.sensor_accel_mps2[0] - out_.sensor_accel_mps2[1],
                     gyro_sigma, accel_sigma);
  if (finding.moved >= 0) {
    settle_.restart(finding.moved, t_s);
    accel_.renew_landing(finding.moved);  // wherever it went, it is a new landing
  }
}

template <typename Scalar>
Mat3T<Scalar> Estimator<Scalar>::to_body(int sensor, Scalar command_rad) const {
  return sensor_to_body_.at(sensor, command_rad + accel_.landing_angle(sensor));
}

template <typename Scalar>
typename Estimator<Scalar>::CorrectedSensor Estimator<Scalar>::correct(std::size_t sensor, const Sample& sample) const {
  const SensorCorrectionT<Scalar>& c = correction_[sensor];
  CorrectedSensor out;
  out.accel.noalias() = c.accel_inverse * sample.accel_mps2[sensor];
  // g-sensitivity is compensated with the sensor's own specific force: it is what the gyro felt.
  out.gyro.noalias() = c.gyro_inverse * sample.gyro_radps[sensor];
  out.gyro.noalias() -= c.gyro_g_compensation * out.accel;
  return out;
}

template <typename Scalar>
typename BiasFilter<Scalar>::LandingColumns Estimator<Scalar>::landing_columns(
    const std::array<Vec3T<Scalar>, kSensorCount>& accel_b) const {
  typename BiasFilter<Scalar>::LandingColumns columns;
  if (!accel_.has_landing_angles()) return columns.setZero();
  // A landing error δ_i turns sensor i's reading of the specific force f by δ_i about u_i; f is
  // the two sensors' mean (their biases are far below the g that makes δ observable).
  const Vec3T<Scalar> force_b = Scalar(0.5) * (accel_b[0] + accel_b[1]);
  columns.col(0) = -sensor_to_body_.axis(0).cross(force_b);
  columns.col(1) = sensor_to_body_.axis(1).cross(force_b);
  return columns;
}

template <typename Scalar>
void Estimator<Scalar>::observe_landings_through_gyro(const std::array<Vec3T<Scalar>, kSensorCount>& gyro_b,
                                                      const std::array<Mat3T<Scalar>, kSensorCount>& rotation) {
  if (!config_.geometry.landing_from_gyro || !accel_.has_landing_angles()) return;
  const Vec3T<Scalar> rate1 = gyro_b[0] - rotation[0] * gyro_.bias(0);
  const Vec3T<Scalar> rate2 = gyro_b[1] - rotation[1] * gyro_.bias(1);
  const Vec3T<Scalar> omega_b = Scalar(0.5) * (rate1 + rate2);
  typename BiasFilter<Scalar>::LandingColumns columns;
  columns.col(0) = -sensor_to_body_.axis(0).cross(omega_b);
  columns.col(1) = sensor_to_body_.axis(1).cross(omega_b);
  // Only while the unit turns by more than 1 °/s across a servo axis (at the Earth rate the
  // columns carry nothing), and only once ω̂ is known better than one sample's noise (not at
  // start-up, before the schedule has shown the filter each bias on its own, nor right after a
  // shock). The cheap test first: most samples of most runs stop there.
  constexpr Scalar kMinCrossRate_radps = Scalar(1.0 * 3.14159265358979323846 / 180.0);
  if (columns.col(0).norm() < kMinCrossRate_radps && columns.col(1).norm() < kMinCrossRate_radps) return;
  const Mat6T<Scalar> p_gyro = gyro_.covariance();
  const Scalar variance = gyro_.measurement_variance();
  Eigen::Matrix<Scalar, 3, 6> h_rate;
  h_rate << Scalar(0.5) * rotation[0], Scalar(0.5) * rotation[1];
  if (!((h_rate * p_gyro * h_rate.transpose()).trace() < Scalar(3) * variance)) return;
  // The residual's noise: both gyros' white noise and what the gyro biases are still unsure of.
  Eigen::Matrix<Scalar, 3, 6> h;
  h << rotation[0], -rotation[1];
  Mat3T<Scalar> noise = h * p_gyro * h.transpose();
  if (!(noise.trace() < Scalar(3) * variance)) return;
  noise.diagonal().array() += variance;
  accel_.observe_landing(rate1 - rate2, columns, noise);
}

template <typename Scalar>
bool Estimator<Scalar>::look_for_step(StepDetector<Scalar>& detector, const BiasUpdateT<Scalar>& update, BiasFilter<Scalar>& filter) {
  // Only steps below the gate: a step above it is the gate's recovery's to re-acquire, and a gross
  // fault (a servo far off its command) the gate's and the servo watch's, so rejected innovations
  // and the time after a recovery are not fed. Uncalibrated, each schedule state has an innovation
  // mean of its own that it would take for steps (docs/estimator.md, "Bias steps below the gate").
  if (!step_detection_) return false;
  if (update.recovered) detector.hold_off(static_cast<Scalar>(kStepHoldOffTimeConstants * config_.step_detector.time_constant_s));
  if (!update.accepted) return detector.on();
  const std::uint32_t alarms_before = detector.detections();
  const bool on = detector.update(update.whitened, update.innovation, nominal_dt_);
  if (config_.step_detector.widen && detector.detections() != alarms_before) {
    filter.widen_biases(static_cast<Scalar>(config_.step_detector.widen_factor * static_cast<double>(detector.innovation_mean().norm())));
    out_.flags |= output_flags::filter_recovered;
  }
  return on;
}

template <typename Scalar>
void Estimator<Scalar>::reset() {
  gyro_.reset();
  accel_.reset();
  settle_.reset();
  watch_.reset();
  gyro_step_.reset();
  accel_step_.reset();
  // The noise found so far stays: the part has not changed, only what it was estimated to be.
  gyro_tuner_.break_stretch();
  accel_tuner_.break_stretch();
  has_previous_ = false;
  for (HeldSample& h : held_) h.valid = false;
}

template <typename Scalar>
void Estimator<Scalar>::hold(std::size_t sensor, double t_s, Scalar command_rad, const CorrectedSensor& corrected) {
  held_[sensor] = {true, t_s, command_rad, corrected};
}

// Linear interpolation between the sensor's two latest readings. Only back in time (the later
// sensor to the earlier's instant), never ahead, and only across one sample interval at one servo
// angle: otherwise the reading stays as it is, as every reading was before this alignment.
template <typename Scalar>
typename Estimator<Scalar>::CorrectedSensor Estimator<Scalar>::at_instant(std::size_t sensor, double t_s, double sensor_t_s,
                                                                         Scalar command_rad,
                                                                         const CorrectedSensor& corrected) const {
  const HeldSample& h = held_[sensor];
  if (!config_.align_sample_instants || !h.valid || h.command_rad != command_rad || !(sensor_t_s > t_s)) return corrected;
  const double interval = sensor_t_s - h.t_s;
  if (!(h.t_s <= t_s) || !(interval <= 1.5 * nominal_dt_s_)) return corrected;
  const auto back = static_cast<Scalar>((sensor_t_s - t_s) / interval);
  CorrectedSensor out;
  out.gyro = corrected.gyro - back * (corrected.gyro - h.corrected.gyro);
  out.accel = corrected.accel - back * (corrected.accel - h.corrected.accel);
  return out;
}

template <typename Scalar>
void Estimator<Scalar>::observe_temperature(int sensor, const Sample& sample) {
  const Scalar temp_c = sample.temp_c[static_cast<std::size_t>(sensor)];
  gyro_.observe_temperature(sensor, temp_c);
  accel_.observe_temperature(sensor, temp_c);
}

template <typename Scalar>
void Estimator<Scalar>::advance_time(double t_s) {
  out_.t_s = t_s;
  out_.flags = 0;
  double dt = nominal_dt_s_;
  if (has_previous_) {
    dt = t_s - previous_t_s_;
    if (!(dt > 0.0) || dt > 5.0 * nominal_dt_s_) {
      out_.flags |= output_flags::timing_anomaly;
      ++timing_anomalies_;
    }
  }
  has_previous_ = true;
  previous_t_s_ = t_s;
  // A non-positive interval carries no time for the bias to wander; a long gap really did pass.
  // A jump beyond kMaxPredictGapS (or a non-finite time) is a damaged time stamp, not a gap: to
  // predict over it would leave P infinite for the rest of the run.
  if (dt > 0.0 && dt <= kMaxPredictGapS) {
    gyro_.predict(static_cast<Scalar>(dt));
    accel_.predict(static_cast<Scalar>(dt));
  }
}

template <typename Scalar>
const typename Estimator<Scalar>::Output& Estimator<Scalar>::step_single(int sensor, const Sample& sample) {
  advance_time(sample.t_s);
  const auto k = static_cast<std::size_t>(sensor);
  follow_commands(sample.t_s, sample.command_rad);
  observe_temperature(sensor, sample);
  const Mat3T<Scalar> rotation = to_body(sensor, sample.command_rad[k]);
  const CorrectedSensor corrected = correct(k, sample);
  hold(k, sample.t_s + (k == 1 ? sample.sensor2_offset_s : 0.0), sample.command_rad[k], corrected);
  held_[1 - k].valid = false;
  out_.sensor_gyro_radps[k].noalias() = rotation * (corrected.gyro - gyro_.bias(sensor));
  out_.sensor_accel_mps2[k].noalias() = rotation * (corrected.accel - accel_.bias(sensor));
  out_.sensor_gyro_radps[1 - k].setZero();
  out_.sensor_accel_mps2[1 - k].setZero();
  out_.gyro_radps = out_.sensor_gyro_radps[k];
  out_.accel_mps2 = out_.sensor_accel_mps2[k];
  out_.flags |= output_flags::degraded | (sensor == 0 ? output_flags::sensor1_used : output_flags::sensor2_used);
  gyro_tuner_.break_stretch();
  accel_tuner_.break_stretch();
  return out_;
}

template <typename Scalar>
const typename Estimator<Scalar>::Output& Estimator<Scalar>::step(const Sample& sample) {
  advance_time(sample.t_s);

  follow_commands(sample.t_s, sample.command_rad);
  std::array<Mat3T<Scalar>, kSensorCount> rotation;
  std::array<Vec3T<Scalar>, kSensorCount> gyro_b;
  std::array<Vec3T<Scalar>, kSensorCount> accel_b;
  std::array<CorrectedSensor, kSensorCount> corrected;
  std::array<CorrectedSensor, kSensorCount> tuner_b;
  const std::array<double, kSensorCount> sensor_t_s{sample.t_s, sample.t_s + sample.sensor2_offset_s};
  for (int i = 0; i < kSensorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    observe_temperature(i, sample);
    rotation[k] = to_body(i, sample.command_rad[k]);
    corrected[k] = correct(k, sample);
  }
  // Both readings at the earlier of the two instants (sensor 1's, as the firmware pairs them), for
  // the filters and the output alike.
  const double instant_s = std::min(sensor_t_s[0], sensor_t_s[1]);
  for (std::size_t k = 0; k < kSensorCount; ++k) {
    const CorrectedSensor c = at_instant(k, instant_s, sensor_t_s[k], sample.command_rad[k], corrected[k]);
    gyro_b[k].noalias() = rotation[k] * c.gyro;
    accel_b[k].noalias() = rotation[k] * c.accel;
    if (config_.noise_tuning.enabled) {
      if (!(tuner_command_rad_[k] == sample.command_rad[k])) {
        tuner_command_rad_[k] = sample.command_rad[k];
        tuner_rotation_[k] = sensor_to_body_.at(static_cast<int>(k), sample.command_rad[k]);
      }
      tuner_b[k].gyro.noalias() = tuner_rotation_[k] * c.gyro;
      tuner_b[k].accel.noalias() = tuner_rotation_[k] * c.accel;
    }
  }

  const bool at_rest = out_.settled[0] && out_.settled[1];
  const bool watch_holds_out = watch_.holds_out(0) || watch_.holds_out(1);
  // A stretch for the noise tuners is one dwell's settled samples without a gap.
  if (!at_rest || watch_holds_out || settle_.commanded(0) || settle_.commanded(1) ||
      (out_.flags & output_flags::timing_anomaly) != 0) {
    gyro_tuner_.break_stretch();
    accel_tuner_.break_stretch();
  }
  if (at_rest && !watch_holds_out) {
    if (config_.noise_tuning.enabled) {
      tune_noise(gyro_tuner_, gyro_, tuner_b[0].gyro, tuner_b[1].gyro);
      tune_noise(accel_tuner_, accel_, tuner_b[0].accel, tuner_b[1].accel);
    }
    out_.flags |= output_flags::filter_updated;
    observe_landings_through_gyro(gyro_b, rotation);
    const BiasUpdateT<Scalar> g = gyro_.update(gyro_b[0] - gyro_b[1], rotation[0], rotation[1]);
    const BiasUpdateT<Scalar> a = accel_.update(accel_b[0] - accel_b[1], rotation[0], rotation[1], landing_columns(accel_b));
    if (!g.accepted) out_.flags |= output_flags::gyro_rejected;
    if (!a.accepted) out_.flags |= output_flags::accel_rejected;
    if (g.recovered || a.recovered) out_.flags |= output_flags::filter_recovered;
    const bool gyro_step = look_for_step(gyro_step_, g, gyro_);
    const bool accel_step = look_for_step(accel_step_, a, accel_);
    if (gyro_step || accel_step) out_.flags |= output_flags::bias_step;
  }
  for (std::size_t k = 0; k < kSensorCount; ++k) hold(k, sensor_t_s[k], sample.command_rad[k], corrected[k]);

  for (int i = 0; i < kSensorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out_.sensor_gyro_radps[k].noalias() = gyro_b[k] - rotation[k] * gyro_.bias(i);
    out_.sensor_accel_mps2[k].noalias() = accel_b[k] - rotation[k] * accel_.bias(i);
  }
  if (at_rest) watch_servos(sample.t_s);
  // A sensor the watch holds out is used only while the other one is turning as commanded: its
  // error is a fixed mis-rotation of the body's rate, the other's a swing of hundreds of °/s.
  std::array<bool, kSensorCount> usable = out_.settled;
  for (int i = 0; i < kSensorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!watch_.holds_out(i)) continue;
    out_.flags |= output_flags::servo_fault;
    out_.settled[k] = false;
    if (usable[1 - k]) usable[k] = false;
  }
  if (usable[0] != out_.settled[0] || usable[1] != out_.settled[1]) out_.flags |= output_flags::degraded;

  // The mean of the settled sensors; while one is in transit its commanded angle is not its
  // true angle, so the other alone. With neither settled (start-up) the mean, flagged degraded.
  const bool use1 = usable[0] || !usable[1];
  const bool use2 = usable[1] || !usable[0];
  if (use1 && use2) {
    out_.gyro_radps = Scalar(0.5) * (out_.sensor_gyro_radps[0] + out_.sensor_gyro_radps[1]);
    out_.accel_mps2 = Scalar(0.5) * (out_.sensor_accel_mps2[0] + out_.sensor_accel_mps2[1]);
  } else {
    const std::size_t only = use1 ? 0 : 1;
    out_.gyro_radps = out_.sensor_gyro_radps[only];
    out_.accel_mps2 = out_.sensor_accel_mps2[only];
  }
  if (use1) out_.flags |= output_flags::sensor1_used;
  if (use2) out_.flags |= output_flags::sensor2_used;
  if (!out_.settled[0] && !out_.settled[1]) out_.flags |= output_flags::degraded;
  return out_;
}

template class Estimator<double>;
template class Estimator<float>;

}  // namespace driftless::est
