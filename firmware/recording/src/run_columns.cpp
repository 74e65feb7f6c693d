#include "driftless/recording/run_rows.hpp"

namespace driftless::run {
namespace {

void append_xyz(std::vector<std::string>& out, const std::string& prefix) {
  for (const char* axis : {"_x", "_y", "_z"}) out.push_back(prefix + axis);
}

}  // namespace

const std::vector<std::string>& corrected_columns() {
  static const std::vector<std::string> columns{"t_s", "gyro_x", "gyro_y", "gyro_z", "acc_x", "acc_y", "acc_z", "flags"};
  return columns;
}

const std::vector<std::string>& bias_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"t_s"};
    for (const char* name : {"bg1", "bg2", "ba1", "ba2", "sbg1", "sbg2", "sba1", "sba2"}) append_xyz(c, name);
    return c;
  }();
  return columns;
}

const std::vector<std::string>& raw_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"t_s", "cmd1", "cmd2"};
    for (const char* name : {"g1", "a1", "g2", "a2"}) append_xyz(c, name);
    c.emplace_back("temp1");
    c.emplace_back("temp2");
    c.emplace_back("sensor2_offset_s");  // optional when read: files before it lack the column
    return c;
  }();
  return columns;
}

const std::vector<std::string>& truth_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"t_s"};
    append_xyz(c, "omega");
    append_xyz(c, "f");
    c.emplace_back("theta1");
    c.emplace_back("theta2");
    for (const char* name : {"bg1", "bg2", "ba1", "ba2"}) append_xyz(c, name);
    c.emplace_back("temp1");
    c.emplace_back("temp2");
    for (const std::string& name : truth_filter_bias_columns()) c.push_back(name);
    return c;
  }();
  return columns;
}

const std::vector<std::string>& status_columns() {
  static const std::vector<std::string> columns{
      "t_s",           "schedule_state", "output_flags",  "calibration_id", "rotation_enabled", "servos_held_out",
      "gyro_updates",  "accel_updates",  "gyro_rejected", "accel_rejected", "pairing_drops",    "tx_frames_dropped",
      "i2c_errors1",   "i2c_errors2",    "sensor_resets1", "sensor_resets2",
      // Added later; readers take them as optional from here (kStatusOptionalFrom).
      "data_ready_timeouts", "data_ready_spurious", "clock_steps", "samples_timed_by_read1", "samples_timed_by_read2"};
  return columns;
}

const std::vector<std::string>& truth_filter_bias_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c;
    for (const char* name : {"bg1_filter", "bg2_filter", "ba1_filter", "ba2_filter"}) append_xyz(c, name);
    return c;
  }();
  return columns;
}

}  // namespace driftless::run
