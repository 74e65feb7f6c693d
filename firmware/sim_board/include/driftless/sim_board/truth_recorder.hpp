#pragma once
// truth.csv (the program's --truth): every truth sample of the simulated unit as a run-folder
// truth row, time since unit boot. The columns and the writer are the recording library's, the
// same that the laptop tools read back.
#include <filesystem>

#include "driftless/hal/clock.hpp"
#include "driftless/recording/run_writers.hpp"
#include "driftless/sim_hal/truth.hpp"

namespace driftless::simboard {

run::TruthRow truth_row(const sim::TruthSample& truth, double unit_t_s);

class TruthRecorder {
 public:
  // Creates `path`; throws csv::CsvError when it cannot.
  explicit TruthRecorder(const std::filesystem::path& path) : writer_(path) {}
  // The sim-clock time of unit boot (the loop's boot_time()); rows before it is set count from 0.
  void set_boot_time(hal::TimeNs boot) { boot_s_ = hal::to_seconds(boot); }
  void write(const sim::TruthSample& truth) { writer_.write(truth_row(truth, truth.t_s - boot_s_)); }
  // Throws csv::CsvError if any write failed.
  void close() { writer_.close(); }

 private:
  run::TruthWriter writer_;
  double boot_s_ = 0.0;
};

}  // namespace driftless::simboard
