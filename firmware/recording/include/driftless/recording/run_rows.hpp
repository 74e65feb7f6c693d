#pragma once
// One row of each file of a run folder, in SI units, and the exact column lists of the files:
//   corrected.csv  the unit's combined, bias-corrected output in the body frame B;
//   bias.csv       both sensors' bias estimates (each in its own frame S_i) and their one-sigma;
//   raw.csv        both sensors' inputs to the estimator, enough to replay it;
//   status.csv     the unit's DRIFTLESS_STATUS (1 Hz): schedule, flags, calibration id, counters;
//   truth.csv      what the simulated unit really experienced (written by the firmware's --truth).
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace driftless::run {

using Vec3 = std::array<double, 3>;
using PerSensor3 = std::array<Vec3, 2>;  // [sensor index 0/1][axis x/y/z]

struct CorrectedRow {
  double t_s = 0.0;
  Vec3 gyro_radps{};
  Vec3 accel_mps2{};
  std::uint16_t flags = 0;  // the estimator's output flags (DRIFTLESS_OUTPUT_FLAGS)
};

struct BiasRow {
  double t_s = 0.0;
  PerSensor3 gyro_bias_radps{};
  PerSensor3 accel_bias_mps2{};
  PerSensor3 gyro_sigma_radps{};
  PerSensor3 accel_sigma_mps2{};
};

struct RawRow {
  double t_s = 0.0;
  std::array<double, 2> command_rad{};
  PerSensor3 gyro_radps{};  // NaN for a sensor that delivered nothing for this sample
  PerSensor3 accel_mps2{};
  std::array<double, 2> temp_c{};
  // Sensor 2's sampling instant minus t_s (DRIFTLESS_RAW_SAMPLE.sensor2_offset); 0 in a
  // recording made before it was carried.
  double sensor2_offset_s = 0.0;
};

// One DRIFTLESS_STATUS, as driftless-recv receives it: what the unit says of itself.
struct StatusRow {
  double t_s = 0.0;
  std::uint8_t schedule_state = 0;
  std::uint16_t output_flags = 0;
  std::uint32_t calibration_id = 0;  // 0: uncalibrated
  bool rotation_enabled = false;
  std::uint8_t servos_held_out = 0;  // bit 0 servo 1, bit 1 servo 2
  std::uint32_t gyro_updates = 0;
  std::uint32_t accel_updates = 0;
  std::uint32_t gyro_rejected_updates = 0;
  std::uint32_t accel_rejected_updates = 0;
  std::uint32_t pairing_drops = 0;
  std::uint32_t tx_frames_dropped = 0;
  std::array<std::uint32_t, 2> i2c_errors{};
  std::array<std::uint32_t, 2> sensor_resets{};
  // Columns added later (0 when reading a file from before them).
  std::uint32_t data_ready_timeouts = 0;
  std::uint32_t data_ready_spurious = 0;
  std::uint32_t clock_steps = 0;
  std::array<std::uint32_t, 2> samples_timed_by_read{};
};

// The sensor that alone delivered this sample (the other's fields are NaN), or -1 for both.
int single_sensor(const RawRow& row);

struct TruthRow {
  double t_s = 0.0;
  Vec3 omega_radps{};  // true angular rate of B, in B
  Vec3 force_mps2{};   // true specific force, in B
  std::array<double, 2> theta_rad{};
  PerSensor3 gyro_bias_radps{};
  PerSensor3 accel_bias_mps2{};
  std::array<double, 2> temp_c{};
  // What each bias filter should hold, in its own coordinates (after the calibration's correction,
  // g-sensitivity compensated; simboard::FilterBiasTruth): what its estimates compare with. NaN
  // while a servo moves, and in files written before these columns existed.
  PerSensor3 filter_gyro_bias_radps = kUnknown;
  PerSensor3 filter_accel_bias_mps2 = kUnknown;

  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  static constexpr PerSensor3 kUnknown{{{kNaN, kNaN, kNaN}, {kNaN, kNaN, kNaN}}};
};

// Header rows, exactly as the files carry them.
const std::vector<std::string>& corrected_columns();
const std::vector<std::string>& bias_columns();
const std::vector<std::string>& raw_columns();
const std::vector<std::string>& truth_columns();
const std::vector<std::string>& status_columns();
// status.csv files from before data_ready_timeouts have the columns up to here only.
inline constexpr std::size_t kStatusOptionalFrom = 16;
// The last columns of truth.csv, TruthRow's filter_* fields; readers take files without them.
const std::vector<std::string>& truth_filter_bias_columns();

// The file names inside a run folder.
inline constexpr const char* kCorrectedFile = "corrected.csv";
inline constexpr const char* kBiasFile = "bias.csv";
inline constexpr const char* kRawFile = "raw.csv";
inline constexpr const char* kTruthFile = "truth.csv";
inline constexpr const char* kStatusFile = "status.csv";

// Seconds from a stream's microsecond stamp. Division by 1e6 is correctly rounded, so the
// shortest text of the result parses back to this very double (and matches the firmware).
[[nodiscard]] inline double seconds_from_usec(std::uint64_t time_usec) { return static_cast<double>(time_usec) / 1e6; }

}  // namespace driftless::run
