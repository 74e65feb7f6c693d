#pragma once
// Readers for the run-folder files. Columns are found by name (extra columns are ignored), rows
// are streamed, and every fault is a csv::CsvError naming file, line and column. With
// skip_bad_rows a bad row is skipped and counted instead (the first few are kept for the report).
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "driftless/csv/csv_error.hpp"
#include "driftless/csv/csv_reader.hpp"
#include "driftless/recording/run_rows.hpp"

namespace driftless::run {

struct ReadOptions {
  bool skip_bad_rows = false;
  // raw.csv: a sensor that delivered nothing for a sample (the firmware ran on the other alone)
  // has "nan" in its fields.
  bool allow_nan = false;
};

struct SkippedRows {
  static constexpr std::size_t kKeep = 10;
  std::size_t count = 0;
  std::vector<std::string> first_messages;  // "file:line: column 'x' (field n): reason", up to kKeep
  // The file ended inside a row (its writer was cut off): that row is left out, and this says so.
  std::optional<std::string> torn_tail;
};

// Streams the named numeric columns of a table.
class NumericRowReader {
 public:
  // Columns from index `optional_from` on may be absent (a file written before they were added):
  // an absent one reads as 0.
  NumericRowReader(const std::filesystem::path& path, const std::vector<std::string>& columns, ReadOptions options = {},
                   std::size_t optional_from = std::numeric_limits<std::size_t>::max());
  NumericRowReader(const csv::CsvText& table, const std::vector<std::string>& columns, ReadOptions options = {},
                   std::size_t optional_from = std::numeric_limits<std::size_t>::max());

  // Next good row's values, in the order of `columns`; false at end of file.
  bool next(std::vector<double>& values);
  [[nodiscard]] std::size_t line_number() const { return csv_.line_number(); }
  [[nodiscard]] const SkippedRows& skipped() const { return skipped_; }
  [[nodiscard]] const std::string& file_name() const { return csv_.file_name(); }

  // Reads the cell of `columns[k]` in the current row as a whole number in [0, max] (0 for an absent optional column).
  [[nodiscard]] long long whole_number(std::size_t k, long long max) const;

  // The current row is wrong in `columns[k]` for a reason only the caller sees (e.g. time going
  // backwards): throws the CsvError naming the cell, or with skip_bad_rows counts it as skipped.
  void refuse_row(std::size_t k, const std::string& reason);

 private:
  void find_columns(std::size_t optional_from);
  static constexpr std::size_t kAbsent = std::numeric_limits<std::size_t>::max();

  csv::CsvReader csv_;
  std::vector<std::string> names_;
  std::vector<std::size_t> index_;
  void count_skipped(const csv::CsvError& e);

  ReadOptions options_;
  SkippedRows skipped_;
};

// raw.csv, each row checked by check_raw_row() against the previous good row.
class RawReader {
 public:
  explicit RawReader(const std::filesystem::path& path, ReadOptions options = {});
  explicit RawReader(const csv::CsvText& table, ReadOptions options = {});
  bool next(RawRow& row);
  [[nodiscard]] std::size_t line_number() const { return reader_.line_number(); }
  [[nodiscard]] const SkippedRows& skipped() const { return reader_.skipped(); }

 private:
  NumericRowReader reader_;
  std::vector<double> values_;
  std::optional<double> last_t_s_;
};

// Whole files, for the report. Throw csv::CsvError. A last row cut off by its writer is left
// out and, with `notes`, said there.
std::vector<CorrectedRow> read_corrected_file(const std::filesystem::path& path, std::vector<std::string>* notes = nullptr);
std::vector<BiasRow> read_bias_file(const std::filesystem::path& path, std::vector<std::string>* notes = nullptr);
std::vector<RawRow> read_raw_file(const std::filesystem::path& path, std::vector<std::string>* notes = nullptr);
std::vector<TruthRow> read_truth_file(const std::filesystem::path& path, std::vector<std::string>* notes = nullptr);
std::vector<StatusRow> read_status_file(const std::filesystem::path& path, std::vector<std::string>* notes = nullptr);

}  // namespace driftless::run
