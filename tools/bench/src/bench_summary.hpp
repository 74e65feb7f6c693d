#pragma once
// Figures over all seeds of one case (scenario × preset × world variant).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bench_run.hpp"

namespace driftless::bench {

inline constexpr double kWindowS = 100.0;
// The long windows: what a unit left alone for minutes keeps (issue 14's lab figures).
inline constexpr double kLongWindowS = 480.0;
inline constexpr double kTurnOnThresholdDph = 10.0;

// RMS over windows and seeds of 100 s window means, per axis, in edge units (°/h or mg).
struct AxisRms {
  Eigen::Vector3d rms = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::size_t windows = 0;
  double norm() const { return rms.norm(); }
};

struct MethodSummary {
  bool present = false;
  AxisRms gyro_dph;
  AxisRms accel_mg;
  AxisRms gyro_long_dph;  // the same over kLongWindowS windows
  AxisRms accel_long_mg;
  std::vector<double> unit_gyro_long_dph;  // per seed (unit): ‖·‖ of its own kLongWindowS RMS
  std::vector<double> unit_accel_long_mg;
  std::vector<std::optional<double>> turn_on_s;  // per seed: time to stay below 10 °/h
  std::vector<std::optional<double>> recovery_s;  // per seed, after the scenario's fault
};

struct BiasSummary {
  std::array<AxisRms, 2> gyro_dph;
  std::array<AxisRms, 2> accel_mg;
  double nees_gyro = std::numeric_limits<double>::quiet_NaN();
  double nees_accel = std::numeric_limits<double>::quiet_NaN();
};

struct CaseSummary {
  std::string scenario, preset, variant, calibration;
  std::vector<std::uint64_t> seeds;
  double duration_s = 0.0;
  double converged_after_s = 0.0;
  std::optional<double> fault_at_s;
  std::array<MethodSummary, kMethodCount> methods;
  std::array<BiasSummary, 2> bias;  // ours, oracle
  double max_truth_offset_ms = 0.0;
  double max_chip_offset_ms = 0.0;            // the true-motion oracle's stream-to-chip matching
  std::uint64_t true_motion_unmatched = 0;
  std::uint64_t step_alarms_before_fault = 0, step_alarms_after_fault = 0;
  std::vector<std::optional<double>> step_alarm_delay_s;  // per run with a fault
  std::uint64_t pairs = 0, pairing_drops = 0;
  std::array<double, 3> i2c_bytes_per_sample{};
  std::array<double, 3> i2c_transactions_per_sample{};
  std::uint64_t gyro_rejected = 0, gyro_recoveries = 0, accel_rejected = 0, accel_recoveries = 0;
  double wall_s = 0.0;
};

// `runs`: every run of one case, the rotating ones and the single-IMU ones.
CaseSummary summarize(std::span<const RunResult> runs);

// A median over seeds, with runs that never met the threshold counted as infinite.
std::optional<double> median_time(const std::vector<std::optional<double>>& times);
std::optional<double> max_time(const std::vector<std::optional<double>>& times);

}  // namespace driftless::bench
