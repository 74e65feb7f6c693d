#pragma once
// One offline estimator run: each raw sample goes through the unit's estimator exactly as the
// firmware feeds it (in the firmware's own arithmetic: double, or float in the microcontroller
// build's host twin, preset mcu-host), and the results are written as corrected.csv and bias.csv (and raw.csv when
// the input was a tlog, so the output folder is a complete run folder for driftless-report).
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "driftless/firmware/estimator_scalar.hpp"
#include "driftless/recording/run_writers.hpp"

namespace driftless::replay {

class ReplayRun {
 public:
  // bias_every: a bias row after every sample whose 1-based index is a multiple of it.
  ReplayRun(const est::EstimatorConfig& config, int bias_every, const std::filesystem::path& out_dir, bool write_raw);

  // sample_index: 1-based index of this sample in the unit's stream (from DRIFTLESS_RAW_SAMPLE's
  // sample_seq), so that bias rows fall on the same samples as the unit's even after a gap.
  void step(const run::RawRow& row, std::uint64_t sample_index);
  void finish();

  [[nodiscard]] std::uint64_t samples() const { return samples_; }
  [[nodiscard]] std::size_t bias_rows() const { return bias_.rows(); }
  [[nodiscard]] const fw::UnitEstimator& estimator() const { return estimator_; }
  [[nodiscard]] std::optional<double> first_t_s() const { return first_t_s_; }
  [[nodiscard]] double last_t_s() const { return last_t_s_; }
  // Whether either servo command ever changed: without it the biases are not observable.
  [[nodiscard]] bool commands_moved() const { return commands_moved_; }

 private:
  fw::UnitEstimator estimator_;
  std::uint64_t bias_every_;
  run::CorrectedWriter corrected_;
  run::BiasWriter bias_;
  std::unique_ptr<run::RawWriter> raw_;
  std::uint64_t samples_ = 0;
  std::optional<double> first_t_s_;
  double last_t_s_ = 0.0;
  std::optional<std::array<double, 2>> first_commands_;
  bool commands_moved_ = false;
};

}  // namespace driftless::replay
