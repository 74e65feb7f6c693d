#pragma once
// A two-sensor replay made from a recording of one real IMU lying still: what driftless-replay
// needs (raw.csv) and what driftless-report scores against (truth.csv), for a unit whose two
// sensors carry real errors instead of simulated ones.
//
// The recording's readings minus the specific force of a level sensor are taken as the part's
// errors (bias, its wander, real noise; the Earth rate of the recording site counts as bias).
// Sensor 1 carries them as recorded; sensor 2 the same recording run backwards in time with its
// axes turned x→y→z→x, so that at any instant the two sensors' noise comes from different moments
// (a time-reversed stationary process has the same statistics) and their biases differ per axis.
// Three more pairings of the same recording (sensor 2 turned x→z→y→x; the two directions of time
// swapped between the sensors) make four replays of one part, so a figure is not one draw.
// Each sensor is then put on its servo of the unit, following the four-state schedule with a
// smooth move, and reads the level, still body's gravity (and its own swing) through its own
// rotation. What this leaves out: the errors do not change with the sensor's orientation (no
// scale factor, misalignment or g-sensitivity: the replay is of an exactly calibrated part), and
// both servos land exactly on their commands.
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "driftless/estimator/geometry.hpp"
#include "driftless/estimator/schedule.hpp"
#include "driftless/recording/run_rows.hpp"

namespace driftless::replay {

inline constexpr int kPairings = 4;

// One reading of the recorded IMU in SI units, in its own frame.
struct SingleImuSample {
  run::Vec3 gyro_radps{};
  run::Vec3 accel_mps2{};
  double temp_c = 0.0;
};

struct PairingOptions {
  double sample_rate_hz = 100.0;  // the recording's samples are taken as uniform at this rate
  double start_s = 0.01;          // t_s of the first sample
  // 0: sensor 1 forward, sensor 2 backwards turned x→y→z→x; 1: sensor 2 turned x→z→y→x instead;
  // 2 and 3: as 0 and 1 with the directions of time swapped between the sensors.
  int pairing = 0;
  // The specific force the still recorded sensor felt, in its frame: subtracted to leave its errors.
  run::Vec3 recorded_force_mps2{0.0, 0.0, 9.80665};
  double move_s = 0.5;            // a servo's smooth move from one end to the other
  double gyro_range_radps = 250.0 * 3.14159265358979323846 / 180.0;  // the chip saturates its gyro here
  est::ScheduleConfig schedule;
  est::Geometry geometry;
};

// Reads a recording with columns gyro_x_dps, gyro_y_dps, gyro_z_dps (°/s), acc_x_g, acc_y_g,
// acc_z_g (g) and temp_C; other columns (its time stamps) are ignored. Throws csv::CsvError naming
// file, line and column for a missing column or a value that is not a finite number.
std::vector<SingleImuSample> read_single_imu_csv(const std::filesystem::path& path);

// The specific force a level, still sensor feels, as this recording shows it: g along the axis of
// the largest mean acceleration, with its sign (so a recording made upside down, or with the
// opposite sign convention, reads as what it is).
run::Vec3 level_force_of(const std::vector<SingleImuSample>& recording);

// Calls `on_pair(raw, truth)` for every sample of the paired unit, as many as the recording has.
// Throws std::invalid_argument for options out of range or a recording of fewer than 2 samples.
void pair_recording(const std::vector<SingleImuSample>& recording, const PairingOptions& options,
                    const std::function<void(const run::RawRow&, const run::TruthRow&)>& on_pair);

}  // namespace driftless::replay
