#pragma once
// Streaming reader for header-first CSV tables of numbers (RFC 4180 quoting within a line).
// Rows are read one at a time into a reused buffer, so an hour of 200 Hz data (720k rows) is
// never held as strings; numbers are parsed with std::from_chars on demand. Every error names
// file, line and column.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "driftless/csv/csv_error.hpp"

namespace driftless::csv {

// What a cell that is empty, "nan" or "inf" means.
enum class NonFinitePolicy {
  reject,       // an error naming the cell: analysis code downstream assumes finite samples
  keep_as_nan,  // empty cells become NaN, "nan"/"inf" keep their value; the caller must cope
};

struct ReaderOptions {
  char delimiter = ',';
  NonFinitePolicy non_finite = NonFinitePolicy::reject;
  // Files whose writer ends every row with a line break (ours: csv_writer.hpp): a last line
  // without one is the writer cut off (killed, power lost) even when its field count is right,
  // since its last number may be cut short. Otherwise only a last line that is ragged or has an
  // open quote counts as cut off (a hand-made file may lack its final line break).
  bool rows_end_with_newline = false;
};

// The end of a file whose writer was cut off inside a row: left out, and said so.
struct TornTail {
  std::size_t line = 0;   // 1-based line number of the cut-off row
  std::size_t bytes = 0;  // its length
};

// A table held in memory (a test, a fuzzer): read exactly as a file with the same bytes.
struct CsvText {
  std::string text;
  std::string name;  // what errors call it, in place of a file name
};

// "FILE: ends inside line L (N bytes without a line end: its writer was cut off); that row is left out"
[[nodiscard]] std::string describe_torn_tail(const std::string& file_name, const TornTail& tail);

class CsvReader {
 public:
  // Opens `path` and reads the header row. Throws CsvError when the file cannot be opened, is
  // empty, or its header has an empty or duplicated column name.
  explicit CsvReader(const std::filesystem::path& path, ReaderOptions options = {});
  // The same on a table in memory (nothing to open; an empty text is an empty file).
  explicit CsvReader(const CsvText& table, ReaderOptions options = {});

  const std::vector<std::string>& header() const { return header_; }
  const std::string& file_name() const { return file_name_; }

  std::optional<std::size_t> find_column(std::string_view name) const;
  // The index of `name`, or a CsvError that lists the columns the file does have.
  std::size_t require_column(std::string_view name) const;

  // Advances to the next data row; false at end of file. Blank lines are skipped. Throws on a
  // row whose field count differs from the header's (a ragged row) or an unterminated quote,
  // except for a last row cut off by its writer (see ReaderOptions), which ends the file: torn_tail().
  bool next_row();
  [[nodiscard]] const std::optional<TornTail>& torn_tail() const { return torn_tail_; }
  // The last row had no line break and was kept (a file that may be hand-made): if its writer was
  // cut off, its last number may be short.
  [[nodiscard]] bool kept_unterminated_last_row() const { return kept_unterminated_; }

  // 1-based line number of the current row in the file.
  std::size_t line_number() const { return line_number_; }
  std::size_t rows_read() const { return rows_read_; }

  std::string_view text(std::size_t column) const;
  // Parses the cell as a double under the reader's NonFinitePolicy; throws naming the cell.
  double number(std::size_t column) const;

 private:
  void read_header();
  bool read_line();
  void split_current_line();
  [[noreturn]] void fail(std::size_t field, std::string_view reason) const;

  std::string file_name_;
  ReaderOptions options_;
  std::unique_ptr<std::istream> stream_;
  std::vector<std::string> header_;
  std::string line_;
  std::string unquoted_;  // storage for fields that needed quote removal
  std::vector<std::string_view> fields_;
  std::size_t line_number_ = 0;
  std::size_t rows_read_ = 0;
  bool line_terminated_ = true;
  bool kept_unterminated_ = false;
  std::optional<TornTail> torn_tail_;
};

// Named numeric columns of a whole table, column-major. Convenience on top of CsvReader.
struct NumericColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[c][row]
  std::optional<std::string> torn_tail;     // describe_torn_tail() of a last row cut off
  bool kept_unterminated_last_row = false;  // CsvReader::kept_unterminated_last_row()
  std::size_t rows() const { return values.empty() ? 0 : values.front().size(); }
  const std::vector<double>& column(std::string_view name) const;
};

// Reads the listed columns (in the given order) of every row. Throws CsvError on a missing
// column, a bad cell, a ragged row, or a file with a header but no data rows.
NumericColumns read_numeric_columns(const std::filesystem::path& path, const std::vector<std::string>& names,
                                    ReaderOptions options = {});
NumericColumns read_numeric_columns(const CsvText& table, const std::vector<std::string>& names, ReaderOptions options = {});

}  // namespace driftless::csv
