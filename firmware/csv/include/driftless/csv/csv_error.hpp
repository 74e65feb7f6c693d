#pragma once
// The one error type of the CSV reader and writer. It carries the place at fault so that a
// message reads like a compiler's: "run.csv:1204: column 'gyro_x' (field 3): not a number 'x1'".
#include <cstddef>
#include <stdexcept>
#include <string>

namespace driftless::csv {

class CsvError : public std::runtime_error {
 public:
  // `line` is 1-based (0 when the fault is not on a line, e.g. the file cannot be opened);
  // `field` is 1-based (0 when the fault concerns the whole line or file).
  CsvError(std::string file, std::size_t line, std::size_t field, std::string column, std::string what);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t field() const { return field_; }
  const std::string& column() const { return column_; }
  // The description without the location prefix.
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t field_;
  std::string column_;
  std::string reason_;
};

}  // namespace driftless::csv
