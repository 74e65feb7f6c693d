#include "driftless/runfiles/raw_row_check.hpp"

#include <cmath>
#include <cstdio>

#include "driftless/estimator/estimator.hpp"

namespace driftless::run {
namespace {

// raw_columns() order: t_s, cmd1, cmd2, then per sensor g_x..z, a_x..z, then temp1, temp2,
// sensor2_offset_s.
constexpr std::size_t kTimeColumn = 0;
constexpr std::size_t kCommandColumn = 1;
constexpr std::size_t gyro_column(std::size_t sensor, std::size_t axis) { return 3 + 6 * sensor + axis; }
constexpr std::size_t accel_column(std::size_t sensor, std::size_t axis) { return 6 + 6 * sensor + axis; }
constexpr std::size_t temp_column(std::size_t sensor) { return 15 + sensor; }
constexpr std::size_t kSensor2OffsetColumn = 17;
// The two chips' instants are paired within a period; a second is no offset but damage.
constexpr double kMaxSensor2OffsetS = 1.0;

std::string seconds_text(double s) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g s", s);
  return text;
}

enum class SensorState { whole, missing, broken };

struct SensorCheck {
  SensorState state = SensorState::whole;
  std::size_t column = 0;  // the first field that breaks it
};

// The temperature may be nan beside a reading: the chip gave none for that sample (e.g. with
// imu.fifo_temperature off), and the filters keep their last temperature offset.
SensorCheck check_sensor(const RawRow& row, std::size_t sensor) {
  std::size_t nan_fields = 0;
  std::optional<std::size_t> first_nan;
  std::optional<std::size_t> first_infinite;
  const auto look = [&](double v, std::size_t column) {
    if (std::isnan(v)) {
      ++nan_fields;
      if (!first_nan) first_nan = column;
    } else if (!std::isfinite(v) && !first_infinite) {
      first_infinite = column;
    }
  };
  for (std::size_t axis = 0; axis < 3; ++axis) {
    look(row.gyro_radps[sensor][axis], gyro_column(sensor, axis));
    look(row.accel_mps2[sensor][axis], accel_column(sensor, axis));
  }
  if (std::isinf(row.temp_c[sensor])) return {SensorState::broken, temp_column(sensor)};
  if (first_infinite) return {SensorState::broken, *first_infinite};
  if (nan_fields == 0) return {SensorState::whole, 0};
  if (nan_fields == 6) return {SensorState::missing, 0};
  return {SensorState::broken, *first_nan};
}

}  // namespace

std::optional<RawRowProblem> check_raw_row(const RawRow& row, std::optional<double> previous_t_s) {
  if (!std::isfinite(row.t_s)) return RawRowProblem{kTimeColumn, "the time stamp is not a finite number"};
  if (previous_t_s) {
    const double step = row.t_s - *previous_t_s;
    if (!(step > 0.0))
      return RawRowProblem{kTimeColumn, "time does not advance (previous sample at t = " + seconds_text(*previous_t_s) +
                                            "): rows out of order, repeated or from another run"};
    if (step > est::kMaxPredictGapS)
      return RawRowProblem{kTimeColumn, "time jumps " + seconds_text(step) + " past the previous sample: a damaged time stamp"};
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (!std::isfinite(row.command_rad[i])) return RawRowProblem{kCommandColumn + i, "the servo command is not a finite angle"};
  }
  if (!(std::abs(row.sensor2_offset_s) <= kMaxSensor2OffsetS))
    return RawRowProblem{kSensor2OffsetColumn, "sensor 2's time offset must be a finite number of at most 1 s"};
  const SensorCheck first = check_sensor(row, 0);
  const SensorCheck second = check_sensor(row, 1);
  for (const SensorCheck& c : {first, second}) {
    if (c.state == SensorState::broken)
      return RawRowProblem{c.column, "a sensor's fields must all be finite, or all be nan (no reading from it)"};
  }
  if (first.state == SensorState::missing && second.state == SensorState::missing)
    return RawRowProblem{gyro_column(0, 0), "neither sensor has a reading (both are nan)"};
  return std::nullopt;
}

}  // namespace driftless::run
