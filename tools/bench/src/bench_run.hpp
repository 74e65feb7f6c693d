#pragma once
// One benchmark run: the real superloop on a simulated unit, in-process, scored sample by sample
// against the simulator's truth, with an oracle estimator and the baselines fed the same samples.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "driftless/estimator/calibration.hpp"
#include "driftless/firmware/unit_config.hpp"
#include "driftless/sim_hal/scenarios.hpp"
#include "error_bins.hpp"

namespace driftless::bench {

// oracle: the firmware's samples, the truth of everything a calibration and the servo angles hold.
// oracle_true_motion: the same estimator, fed each chip's own errors on top of the true input at
// sensor 1's true instant without the airframe vibration; it knows what no firmware can (when and
// what each chip sampled of the motion), so it is the limit the sensors' errors set.
enum class Method { ours, oracle, oracle_true_motion, raw, turn_on, single_imu };
inline constexpr std::size_t kMethodCount = 6;
inline constexpr std::array<const char*, kMethodCount> kMethodNames{
    "driftless", "oracle", "oracle, true motion", "no compensation", "turn-on calibration", "single IMU, no rotation"};
inline constexpr std::array<const char*, kMethodCount> kMethodKeys{"driftless", "oracle", "oracle_true_motion",
                                                                   "raw",       "turn_on", "single_imu"};

inline constexpr double kBinS = 10.0;         // residual bins; windows are multiples of this
inline constexpr double kAllanBinS = 0.1;     // bins kept for the Allan deviation
inline constexpr double kCalibrationS = 60.0;  // turn-on calibration length

struct RunSpec {
  fw::UnitConfig firmware;  // the unit configuration; a fitted `calibration` replaces its calibration
  sim::Scenario scenario;   // already scaled and varied
  std::string preset;
  std::string variant = "none";
  std::uint64_t seed = 1;       // the run: noise, in-run bias walks, servo repeatability
  std::uint64_t unit_seed = 1;  // the unit's fixed errors (the same unit is calibrated and run)
  // "none": the firmware runs uncalibrated; "fit": with `calibration`, fitted from a calibration
  // rig run of the same unit. The oracle always knows the unit's true calibration.
  std::string calibration_mode = "none";
  std::optional<est::Calibration> calibration;
  // Calibrated runs: the terms the oracle takes from `calibration` instead of the truth
  // (oracle_fitted.hpp); empty, it knows the whole true calibration.
  std::vector<std::string> oracle_fitted;
  double duration_s = 600.0;
  double converged_after_s = 300.0;  // NEES and residuals count only from here
  bool single_imu = false;           // rotation stopped right after start; scores only the single-IMU method
  bool keep_allan_series = false;
};

struct MethodTrace {
  bool present = false;
  ErrorBins gyro{kBinS};
  ErrorBins accel{kBinS};
  ErrorBins gyro_fine{kAllanBinS};   // filled only with keep_allan_series
  ErrorBins accel_fine{kAllanBinS};
};

// Error of one estimator's bias estimates against the true bias, per sensor, in S_i.
struct BiasTrace {
  std::array<ErrorBins, 2> gyro{ErrorBins(kBinS), ErrorBins(kBinS)};
  std::array<ErrorBins, 2> accel{ErrorBins(kBinS), ErrorBins(kBinS)};
  std::array<double, 2> nees_sum{};  // gyro, accel filter
  double nees_count = 0.0;
};

struct RunResult {
  RunSpec spec;
  std::array<MethodTrace, kMethodCount> methods;
  std::array<BiasTrace, 2> bias;  // 0: ours, 1: oracle
  std::optional<double> fault_at_s;
  std::uint64_t pairs = 0;
  std::uint64_t pairing_drops = 0;
  double max_truth_offset_s = 0.0;       // largest time between a sample and its matched truth
  // The true-motion oracle: the largest time between a stream sample's instant and the chip sample
  // it was matched with, and the samples it left out because a chip sample was not found near it.
  double max_chip_offset_s = 0.0;
  // Times the firmware's output flag bias_step came on, before the fault (or in a run without
  // one: false alarms) and from it; the delay from the fault to the first alarm after it.
  std::uint32_t step_alarms_before_fault = 0;
  std::uint32_t step_alarms_after_fault = 0;
  std::optional<double> step_alarm_delay_s;
  std::uint64_t true_motion_unmatched = 0;
  std::uint64_t unscored_samples = 0;    // samples that came before any truth to score them against
  std::array<double, 3> i2c_bytes_per_sample{};  // IMU 1, IMU 2, PWM chip
  std::array<double, 3> i2c_transactions_per_sample{};
  std::array<std::uint32_t, 3> gyro_filter_counts{};  // accepted, rejected, recoveries
  std::array<std::uint32_t, 3> accel_filter_counts{};
  double wall_s = 0.0;
  std::string error;  // non-empty: the run could not start
};

RunResult run_case(const RunSpec& spec);

}  // namespace driftless::bench
