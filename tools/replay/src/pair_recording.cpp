#include "pair_recording.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "driftless/csv/csv_reader.hpp"

namespace driftless::replay {
namespace {

constexpr double kStandardGravity_mps2 = 9.80665;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

Eigen::Vector3d vec(const run::Vec3& v) { return {v[0], v[1], v[2]}; }
run::Vec3 arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Sensor 2's errors: the recording's axes turned x→y→z→x (its x error is the recording's z error),
// or the other way round.
Eigen::Vector3d turned(const Eigen::Vector3d& v, int pairing) {
  if (pairing % 2 == 0) return {v.z(), v.x(), v.y()};
  return {v.y(), v.z(), v.x()};
}

// Where one servo is: it starts at rest on its first command and moves smoothly (a raised cosine
// over move_s) to every new command.
class ServoPath {
 public:
  ServoPath(double start_rad, double move_s) : from_rad_(start_rad), to_rad_(start_rad), move_s_(move_s) {}
  void command(double t_s, double command_rad) {
    if (command_rad == to_rad_) return;
    from_rad_ = angle(t_s);
    to_rad_ = command_rad;
    commanded_at_s_ = t_s;
  }
  double angle(double t_s) const { return from_rad_ + (to_rad_ - from_rad_) * progress(t_s); }
  double rate(double t_s) const {
    const double tau = t_s - commanded_at_s_;
    if (!(tau > 0.0 && tau < move_s_)) return 0.0;
    return (to_rad_ - from_rad_) * 0.5 * std::numbers::pi / move_s_ * std::sin(std::numbers::pi * tau / move_s_);
  }

 private:
  double progress(double t_s) const {
    const double tau = t_s - commanded_at_s_;
    if (!(tau < move_s_)) return 1.0;
    if (!(tau > 0.0)) return 0.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * tau / move_s_));
  }
  double from_rad_;
  double to_rad_;
  double move_s_;
  double commanded_at_s_ = -1e300;
};

}  // namespace

std::vector<SingleImuSample> read_single_imu_csv(const std::filesystem::path& path) {
  const std::vector<std::string> names{"gyro_x_dps", "gyro_y_dps", "gyro_z_dps", "acc_x_g", "acc_y_g", "acc_z_g", "temp_C"};
  const csv::NumericColumns table = csv::read_numeric_columns(path, names);
  std::vector<SingleImuSample> out(table.rows());
  for (std::size_t r = 0; r < out.size(); ++r) {
    for (std::size_t a = 0; a < 3; ++a) {
      out[r].gyro_radps[a] = table.values[a][r] * kRadPerDeg;
      out[r].accel_mps2[a] = table.values[3 + a][r] * kStandardGravity_mps2;
    }
    out[r].temp_c = table.values[6][r];
  }
  return out;
}

run::Vec3 level_force_of(const std::vector<SingleImuSample>& recording) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const SingleImuSample& s : recording) mean += vec(s.accel_mps2);
  Eigen::Index axis = 0;
  mean.cwiseAbs().maxCoeff(&axis);
  run::Vec3 force{0.0, 0.0, 0.0};
  force[static_cast<std::size_t>(axis)] = mean[axis] < 0.0 ? -kStandardGravity_mps2 : kStandardGravity_mps2;
  return force;
}

void pair_recording(const std::vector<SingleImuSample>& recording, const PairingOptions& options,
                    const std::function<void(const run::RawRow&, const run::TruthRow&)>& on_pair) {
  if (recording.size() < 2) throw std::invalid_argument("the recording has fewer than 2 samples");
  if (!(options.sample_rate_hz > 0.0 && std::isfinite(options.sample_rate_hz)))
    throw std::invalid_argument("the sample rate must be a finite rate above 0 Hz");
  if (!(options.move_s > 0.0 && options.move_s < options.schedule.settle_s))
    throw std::invalid_argument("a servo's move must take more than 0 s and less than the schedule's settle time");
  if (!(options.gyro_range_radps > 0.0)) throw std::invalid_argument("the gyro range must be above 0");
  if (options.pairing < 0 || options.pairing >= kPairings) throw std::invalid_argument("the pairing must be 0, 1, 2 or 3");
  const Eigen::Vector3d recorded_force = vec(options.recorded_force_mps2);
  const Eigen::Vector3d body_force(0.0, 0.0, kStandardGravity_mps2);  // the unit stands level and still
  const std::size_t n = recording.size();

  const est::ScheduleState first = est::schedule_at(options.schedule, 0.0);
  std::array<ServoPath, 2> servo{ServoPath(first.command_rad[0], options.move_s), ServoPath(first.command_rad[1], options.move_s)};
  run::RawRow raw;
  run::TruthRow truth;
  truth.gyro_bias_radps = run::TruthRow::kUnknown;  // the part's bias cannot be told apart from its noise
  truth.accel_bias_mps2 = run::TruthRow::kUnknown;
  for (std::size_t k = 0; k < n; ++k) {
    const double schedule_t_s = static_cast<double>(k) / options.sample_rate_hz;
    const double t_s = options.start_s + schedule_t_s;
    const est::ScheduleState state = est::schedule_at(options.schedule, schedule_t_s);
    const bool swapped = options.pairing >= 2;
    const std::array<const SingleImuSample*, 2> source{&recording[swapped ? n - 1 - k : k], &recording[swapped ? k : n - 1 - k]};
    raw.t_s = t_s;
    truth.t_s = t_s;
    truth.omega_radps = {0.0, 0.0, 0.0};
    truth.force_mps2 = arr(body_force);
    for (std::size_t i = 0; i < 2; ++i) {
      servo[i].command(schedule_t_s, state.command_rad[i]);
      const int sensor = static_cast<int>(i);
      const double angle = servo[i].angle(schedule_t_s);
      const Eigen::Matrix3d to_body = est::sensor_to_body<double>(options.geometry, sensor, angle);
      Eigen::Vector3d gyro_error = vec(source[i]->gyro_radps);
      Eigen::Vector3d accel_error = vec(source[i]->accel_mps2) - recorded_force;
      if (i == 1) {
        gyro_error = turned(gyro_error, options.pairing);
        accel_error = turned(accel_error, options.pairing);
      }
      const Eigen::Vector3d swing_b = servo[i].rate(schedule_t_s) * options.geometry.axis[i];
      const Eigen::Vector3d gyro = (to_body.transpose() * swing_b + gyro_error)
                                       .cwiseMax(-options.gyro_range_radps)
                                       .cwiseMin(options.gyro_range_radps);
      raw.command_rad[i] = state.command_rad[i];
      raw.gyro_radps[i] = arr(gyro);
      raw.accel_mps2[i] = arr(to_body.transpose() * body_force + accel_error);
      raw.temp_c[i] = source[i]->temp_c;
      truth.theta_rad[i] = angle;
      truth.temp_c[i] = source[i]->temp_c;
    }
    on_pair(raw, truth);
  }
}

}  // namespace driftless::replay
