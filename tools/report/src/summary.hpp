#pragma once
// summary.md: the run in one page of tables a person can read (also printed on the terminal).
#include <cstdint>
#include <string>
#include <vector>

#include "coast.hpp"
#include "figures.hpp"
#include "gyro_series.hpp"
#include "run_data.hpp"

namespace driftless::report {

struct FigureOutcome {
  std::string file;         // PNG name inside the output folder
  std::string description;
  std::string problem;      // empty when drawn
};

// The calibration the report itself was given (--calibration, or the one --config names): what
// the raw-gyro panels are de-rotated with. id 0: none.
struct ReportCalibration {
  std::string description;
  std::uint32_t id = 0;
};

std::string summary_markdown(const RunData& run, const ReportCalibration& calibration, const CorrectedGyroSeries& corrected,
                             const AllanSet& allan, const CoastResult& coast, const std::vector<FigureOutcome>& figures);

}  // namespace driftless::report
