#include "driftless/estimator/estimator.hpp"

namespace driftless::est {

template <typename Scalar>
Estimator<Scalar>::Estimator(const EstimatorConfig& config)
    : config_(config),
      nominal_dt_s_(1.0 / config.sample_rate_hz),
      correction_{sensor_correction<Scalar>(config.sensor_calibration[0]), sensor_correction<Scalar>(config.sensor_calibration[1])},
      settle_(config.schedule.settle_s),
      gyro_(config.gyro, nominal_dt_s_),
      accel_(config.accel, nominal_dt_s_) {}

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
void Estimator<Scalar>::reset() {
  gyro_.reset();
  accel_.reset();
  settle_.reset();
  has_previous_ = false;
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
  if (dt > 0.0) {
    gyro_.predict(static_cast<Scalar>(dt));
    accel_.predict(static_cast<Scalar>(dt));
  }
}

template <typename Scalar>
const typename Estimator<Scalar>::Output& Estimator<Scalar>::step_single(int sensor, const Sample& sample) {
  advance_time(sample.t_s);
  const auto k = static_cast<std::size_t>(sensor);
  std::array<double, kSensorCount> commands{static_cast<double>(sample.command_rad[0]), static_cast<double>(sample.command_rad[1])};
  out_.settled = settle_.update(sample.t_s, commands);
  observe_temperature(sensor, sample);
  const Mat3T<Scalar> to_body = sensor_to_body<Scalar>(config_.geometry, sensor, sample.command_rad[k]);
  const CorrectedSensor corrected = correct(k, sample);
  out_.sensor_gyro_radps[k].noalias() = to_body * (corrected.gyro - gyro_.bias(sensor));
  out_.sensor_accel_mps2[k].noalias() = to_body * (corrected.accel - accel_.bias(sensor));
  out_.sensor_gyro_radps[1 - k].setZero();
  out_.sensor_accel_mps2[1 - k].setZero();
  out_.gyro_radps = out_.sensor_gyro_radps[k];
  out_.accel_mps2 = out_.sensor_accel_mps2[k];
  out_.flags |= output_flags::degraded | (sensor == 0 ? output_flags::sensor1_used : output_flags::sensor2_used);
  return out_;
}

template <typename Scalar>
const typename Estimator<Scalar>::Output& Estimator<Scalar>::step(const Sample& sample) {
  advance_time(sample.t_s);

  out_.settled = settle_.update(sample.t_s, {static_cast<double>(sample.command_rad[0]),
                                             static_cast<double>(sample.command_rad[1])});
  std::array<Mat3T<Scalar>, kSensorCount> to_body;
  std::array<Vec3T<Scalar>, kSensorCount> gyro_b;
  std::array<Vec3T<Scalar>, kSensorCount> accel_b;
  for (int i = 0; i < kSensorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    observe_temperature(i, sample);
    to_body[k] = sensor_to_body<Scalar>(config_.geometry, i, sample.command_rad[k]);
    const CorrectedSensor corrected = correct(k, sample);
    gyro_b[k].noalias() = to_body[k] * corrected.gyro;
    accel_b[k].noalias() = to_body[k] * corrected.accel;
  }

  if (out_.settled[0] && out_.settled[1]) {
    out_.flags |= output_flags::filter_updated;
    const BiasUpdate g = gyro_.update(gyro_b[0] - gyro_b[1], to_body[0], to_body[1]);
    const BiasUpdate a = accel_.update(accel_b[0] - accel_b[1], to_body[0], to_body[1]);
    if (!g.accepted) out_.flags |= output_flags::gyro_rejected;
    if (!a.accepted) out_.flags |= output_flags::accel_rejected;
    if (g.recovered || a.recovered) out_.flags |= output_flags::filter_recovered;
  }

  for (int i = 0; i < kSensorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out_.sensor_gyro_radps[k].noalias() = gyro_b[k] - to_body[k] * gyro_.bias(i);
    out_.sensor_accel_mps2[k].noalias() = accel_b[k] - to_body[k] * accel_.bias(i);
  }

  // The mean of the settled sensors; while one is in transit its commanded angle is not its
  // true angle, so the other alone. With neither settled (start-up) the mean, flagged degraded.
  const bool use1 = out_.settled[0] || !out_.settled[1];
  const bool use2 = out_.settled[1] || !out_.settled[0];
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
