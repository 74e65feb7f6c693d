#include "driftless/recording/run_writers.hpp"

#include <vector>

namespace driftless::run {
namespace {

void append(std::vector<csv::Cell>& cells, const Vec3& v) {
  for (double x : v) cells.emplace_back(x);
}

}  // namespace

CorrectedWriter::CorrectedWriter(const std::filesystem::path& path) : csv_(path, corrected_columns()) {}

void CorrectedWriter::write(const CorrectedRow& row) {
  std::vector<csv::Cell> cells{row.t_s};
  append(cells, row.gyro_radps);
  append(cells, row.accel_mps2);
  cells.emplace_back(static_cast<long long>(row.flags));
  csv_.write_row(cells);
  ++rows_;
}

BiasWriter::BiasWriter(const std::filesystem::path& path) : csv_(path, bias_columns()) {}

void BiasWriter::write(const BiasRow& row) {
  std::vector<csv::Cell> cells{row.t_s};
  for (const PerSensor3* group : {&row.gyro_bias_radps, &row.accel_bias_mps2, &row.gyro_sigma_radps, &row.accel_sigma_mps2}) {
    append(cells, (*group)[0]);
    append(cells, (*group)[1]);
  }
  csv_.write_row(cells);
  ++rows_;
}

RawWriter::RawWriter(const std::filesystem::path& path) : csv_(path, raw_columns()) {}

void RawWriter::write(const RawRow& row) {
  std::vector<csv::Cell> cells{row.t_s, row.command_rad[0], row.command_rad[1]};
  append(cells, row.gyro_radps[0]);
  append(cells, row.accel_mps2[0]);
  append(cells, row.gyro_radps[1]);
  append(cells, row.accel_mps2[1]);
  cells.emplace_back(row.temp_c[0]);
  cells.emplace_back(row.temp_c[1]);
  cells.emplace_back(row.sensor2_offset_s);
  csv_.write_row(cells);
  ++rows_;
}

StatusWriter::StatusWriter(const std::filesystem::path& path) : csv_(path, status_columns()) {}

void StatusWriter::write(const StatusRow& row) {
  std::vector<csv::Cell> cells{row.t_s};
  for (const long long whole :
       {static_cast<long long>(row.schedule_state), static_cast<long long>(row.output_flags),
        static_cast<long long>(row.calibration_id), static_cast<long long>(row.rotation_enabled ? 1 : 0),
        static_cast<long long>(row.servos_held_out), static_cast<long long>(row.gyro_updates),
        static_cast<long long>(row.accel_updates), static_cast<long long>(row.gyro_rejected_updates),
        static_cast<long long>(row.accel_rejected_updates), static_cast<long long>(row.pairing_drops),
        static_cast<long long>(row.tx_frames_dropped), static_cast<long long>(row.i2c_errors[0]),
        static_cast<long long>(row.i2c_errors[1]), static_cast<long long>(row.sensor_resets[0]),
        static_cast<long long>(row.sensor_resets[1]), static_cast<long long>(row.data_ready_timeouts),
        static_cast<long long>(row.data_ready_spurious), static_cast<long long>(row.clock_steps),
        static_cast<long long>(row.samples_timed_by_read[0]), static_cast<long long>(row.samples_timed_by_read[1])}) {
    cells.emplace_back(whole);
  }
  csv_.write_row(cells);
  ++rows_;
}

TruthWriter::TruthWriter(const std::filesystem::path& path) : csv_(path, truth_columns()) {}

void TruthWriter::write(const TruthRow& row) {
  std::vector<csv::Cell> cells{row.t_s};
  append(cells, row.omega_radps);
  append(cells, row.force_mps2);
  cells.emplace_back(row.theta_rad[0]);
  cells.emplace_back(row.theta_rad[1]);
  for (const PerSensor3* group : {&row.gyro_bias_radps, &row.accel_bias_mps2}) {
    append(cells, (*group)[0]);
    append(cells, (*group)[1]);
  }
  cells.emplace_back(row.temp_c[0]);
  cells.emplace_back(row.temp_c[1]);
  for (const PerSensor3* group : {&row.filter_gyro_bias_radps, &row.filter_accel_bias_mps2}) {
    append(cells, (*group)[0]);
    append(cells, (*group)[1]);
  }
  csv_.write_row(cells);
}

}  // namespace driftless::run
