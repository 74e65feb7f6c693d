#pragma once
// A run folder loaded for the report: corrected.csv and bias.csv (required), raw.csv (optional:
// the raw figures need it) and the simulator's truth (optional), with the joins the figures need.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "driftless/recording/run_rows.hpp"

namespace driftless::report {

struct RunData {
  std::filesystem::path dir;
  std::vector<run::CorrectedRow> corrected;
  std::vector<run::BiasRow> bias;
  std::vector<run::RawRow> raw;
  // The estimator's flags of each raw sample (from the corrected row with the same t_s; 0 when
  // there is none, which counts as "not settled").
  std::vector<std::uint16_t> raw_flags;
  std::vector<run::TruthRow> truth;
  std::optional<std::filesystem::path> truth_path;
  // status.csv (driftless-recv writes it; replay and older runs have none): what the unit said
  // of itself, its calibration id among it.
  std::vector<run::StatusRow> status;
  std::vector<std::string> notes;  // what could not be done and why

  [[nodiscard]] bool has_truth() const { return !truth.empty(); }
  [[nodiscard]] double t_begin() const { return corrected.front().t_s; }
  [[nodiscard]] double t_end() const { return corrected.back().t_s; }
  // When the gyro filter had converged: the first bias row where every gyro bias σ is within
  // twice its final value (the start of the run without bias rows).
  [[nodiscard]] double converged_t_s() const;
  // Index of the truth row nearest in time to t_s (truth must be present).
  [[nodiscard]] std::size_t truth_index(double t_s) const;

  // The truth a bias estimate compares with. With truth.csv's *_filter columns (a truth.csv from
  // this driftless): what each filter should hold, i.e. the bias after the calibration's correction
  // with the g-sensitivity compensated; the nearest row at or before t_s that has it (they are
  // empty while a servo moves), or null when there is none within 10 s. Without those columns: the
  // raw sensor bias, which a calibrated unit's filter does not estimate.
  [[nodiscard]] bool has_filter_truth() const { return filter_truth; }
  [[nodiscard]] const run::TruthRow* bias_truth_row(double t_s) const;
  [[nodiscard]] static const run::Vec3& bias_truth(const run::TruthRow& row, bool filter, bool gyro, std::size_t sensor);
  // One line that says which truth the bias figures and table use (Markdown or figure text).
  [[nodiscard]] std::string bias_truth_description(bool markdown) const;

  bool filter_truth = false;  // truth.csv has the *_filter columns (set by load_run)
};

// Throws csv::CsvError (naming file, line, column) or std::runtime_error (missing files, a
// corrected.csv without rows, time stamps not increasing).
RunData load_run(const std::filesystem::path& dir, const std::optional<std::filesystem::path>& truth_file);

// Sensor i (0/1) was settled on a sample with these flags (its data are valid for analysis).
[[nodiscard]] bool sensor_settled(std::uint16_t flags, int sensor);
// The combined output is not degraded (some sensor was settled).
[[nodiscard]] bool output_valid(std::uint16_t flags);

}  // namespace driftless::report
