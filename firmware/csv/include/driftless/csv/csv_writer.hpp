#pragma once
// Small CSV writer. Numbers are written with the shortest text that reads back to the same
// double (std::to_chars), so a table written and read again is bit-exact.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "driftless/csv/csv_error.hpp"
#include "driftless/csv/periodic_sync.hpp"

namespace driftless::csv {

// Shortest round-trip text of `value` ("nan", "inf", "-inf" for non-finite values).
std::string format_number(double value);
// `text` quoted per RFC 4180 when it holds the delimiter, a quote or a line break.
std::string quote_if_needed(std::string_view text, char delimiter = ',');

using Cell = std::variant<std::string_view, double, long long>;

class CsvWriter {
 public:
  // Creates (truncates) `path` and writes the header row. Throws CsvError when it cannot. Rows
  // reach the OS within a second and the disk within ten (periodic_sync.hpp).
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header, char delimiter = ',');

  // Writes one row; throws CsvError when the cell count differs from the header's.
  void write_row(std::initializer_list<Cell> cells);
  void write_row(const std::vector<Cell>& cells);

  // Flushes and closes; throws CsvError if any write failed (disk full, I/O error). Called by
  // the destructor too, where a failure can no longer be reported: call it explicitly.
  void close();
  ~CsvWriter();

  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

 private:
  template <typename Range>
  void write_cells(const Range& cells);

  std::string file_name_;
  std::ofstream stream_;
  std::size_t columns_;
  std::size_t line_number_ = 1;
  char delimiter_;
  std::string buffer_;
  std::unique_ptr<PeriodicSync> sync_;
};

}  // namespace driftless::csv
