#include "driftless/csv/csv_error.hpp"

namespace driftless::csv {
namespace {

// Built with append() only: GCC 12 reports a false -Wrestrict on chains of operator+.
std::string located_message(const std::string& file, std::size_t line, std::size_t field, const std::string& column,
                            const std::string& what) {
  std::string message = file;
  if (line > 0) message.append(":").append(std::to_string(line));
  message.append(": ");
  if (!column.empty()) {
    message.append("column '").append(column).append("'");
    if (field > 0) message.append(" (field ").append(std::to_string(field)).append(")");
    message.append(": ");
  } else if (field > 0) {
    message.append("field ").append(std::to_string(field)).append(": ");
  }
  return message.append(what);
}

}  // namespace

CsvError::CsvError(std::string file, std::size_t line, std::size_t field, std::string column, std::string what)
    : std::runtime_error(located_message(file, line, field, column, what)),
      file_(std::move(file)),
      line_(line),
      field_(field),
      column_(std::move(column)),
      reason_(std::move(what)) {}

}  // namespace driftless::csv
