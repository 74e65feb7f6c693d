#pragma once
// First cut of a recording: runs of samples in which a sensor is settled (est::SettleTracker on
// the commanded angles, as the firmware decides it) at one command, averaged over fixed windows.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "driftless/calibrate/recording.hpp"
#include "driftless/estimator/estimator_config.hpp"

namespace driftless::cal {

struct SettledWindow {
  int sensor = 0;
  int dwell = 0;  // counts this sensor's servo moves (a new command or settling again starts one)
  double t_s = 0.0;
  double command_rad = 0.0;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  double gyro_spread_radps = 0.0;  // RMS over axes of the samples' deviation from the mean
  double accel_spread_mps2 = 0.0;
  std::size_t first_row = 0;       // rows [first_row, last_row] of the recording
  std::size_t last_row = 0;
};

struct SettledRecording {
  std::vector<SettledWindow> windows;                        // both sensors, in time order per sensor
  std::vector<std::array<bool, est::kSensorCount>> settled;  // per row
  double sample_interval_s = 0.0;                            // median spacing of the rows
};

SettledRecording settled_windows(const Recording& recording, double settle_s, double window_s);

}  // namespace driftless::cal
