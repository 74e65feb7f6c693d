#pragma once
// What driftless-bench writes: a markdown report, machine-readable JSON, and Allan-deviation
// plots of the residual of each method.
#include <filesystem>
#include <span>
#include <string>

#include "bench_run.hpp"
#include "bench_summary.hpp"

namespace driftless::bench {

struct ReportHeader {
  std::string command;
  std::string seeds;
  double duration_scale = 1.0;
  double total_wall_s = 0.0;
  std::string oracle_fitted;  // the terms the oracle of calibrated runs took from the fit (empty: none)
  std::string calibration_section;  // markdown: how the fitted calibrations compare with the truth
};

std::string markdown_report(const ReportHeader& header, std::span<const CaseSummary> cases);
std::string json_report(const ReportHeader& header, std::span<const CaseSummary> cases);

// Writes <dir>/allan-<scenario>-<preset>[-calibrated].{gp,png} from the runs that kept their fine series.
// Returns the PNG path, or an empty path with `error` set.
std::filesystem::path write_allan_plot(std::span<const RunResult> runs, const std::filesystem::path& dir, std::string& error);

}  // namespace driftless::bench
