#pragma once
// truth.csv (the program's --truth): every truth sample of the simulated unit as a run-folder
// truth row, time since unit boot. The columns and the writer are the recording library's, the
// same that the laptop tools read back.
#include <filesystem>
#include <optional>
#include <utility>

#include "driftless/hal/clock.hpp"
#include "driftless/recording/run_writers.hpp"
#include "driftless/sim_board/filter_bias_truth.hpp"
#include "driftless/sim_hal/truth.hpp"

namespace driftless::simboard {

// `filter_bias`: also the bias each filter should hold (the row's filter_* fields; NaN without).
run::TruthRow truth_row(const sim::TruthSample& truth, double unit_t_s, const FilterBiasTruth* filter_bias = nullptr);

class TruthRecorder {
 public:
  // Creates `path`; throws csv::CsvError when it cannot. `filter_bias` maps the truth into the
  // running estimator's coordinates for the filter_* columns.
  explicit TruthRecorder(const std::filesystem::path& path, std::optional<FilterBiasTruth> filter_bias = std::nullopt)
      : writer_(path), filter_bias_(std::move(filter_bias)) {}
  // The sim-clock time of unit boot (the loop's boot_time()); rows before it is set count from 0.
  void set_boot_time(hal::TimeNs boot) { boot_s_ = hal::to_seconds(boot); }
  void write(const sim::TruthSample& truth) {
    writer_.write(truth_row(truth, truth.t_s - boot_s_, filter_bias_ ? &*filter_bias_ : nullptr));
  }
  // Throws csv::CsvError if any write failed.
  void close() { writer_.close(); }

 private:
  run::TruthWriter writer_;
  std::optional<FilterBiasTruth> filter_bias_;
  double boot_s_ = 0.0;
};

}  // namespace driftless::simboard
