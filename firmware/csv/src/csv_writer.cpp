#include "driftless/csv/csv_writer.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace driftless::csv {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> text{};
  const auto [end, ec] = std::to_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{}) throw CsvError("", 0, 0, "", "cannot format a number");  // 32 chars always suffice
  return std::string(text.data(), end);
}

std::string quote_if_needed(std::string_view text, char delimiter) {
  if (text.find_first_of(std::string{delimiter, '"', '\n', '\r'}) == std::string_view::npos &&
      (text.empty() || (text.front() != ' ' && text.back() != ' '))) {
    return std::string(text);
  }
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& header, char delimiter)
    : file_name_(path.string()), columns_(header.size()), delimiter_(delimiter) {
  stream_.open(path, std::ios::binary | std::ios::trunc);
  if (!stream_) throw CsvError(file_name_, 0, 0, "", "cannot open file for writing");
  sync_ = std::make_unique<PeriodicSync>(path);
  std::vector<Cell> cells;
  cells.reserve(header.size());
  for (const auto& name : header) cells.emplace_back(std::string_view{name});
  write_cells(cells);
  stream_.flush();  // a writer killed in its first second still leaves a file with its header
}

void CsvWriter::write_row(std::initializer_list<Cell> cells) { write_cells(cells); }
void CsvWriter::write_row(const std::vector<Cell>& cells) { write_cells(cells); }

template <typename Range>
void CsvWriter::write_cells(const Range& cells) {
  if (cells.size() != columns_) {
    throw CsvError(file_name_, line_number_ + 1, 0, "",
                   "row of " + std::to_string(cells.size()) + " cells for a header of " + std::to_string(columns_));
  }
  buffer_.clear();
  bool first = true;
  for (const Cell& cell : cells) {
    if (!first) buffer_ += delimiter_;
    first = false;
    if (const auto* text = std::get_if<std::string_view>(&cell)) {
      buffer_ += quote_if_needed(*text, delimiter_);
    } else if (const auto* number = std::get_if<double>(&cell)) {
      buffer_ += format_number(*number);
    } else {
      buffer_ += std::to_string(std::get<long long>(cell));
    }
  }
  buffer_ += '\n';
  stream_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  ++line_number_;
  if (sync_) sync_->after_write(stream_);
}

void CsvWriter::close() {
  if (!stream_.is_open()) return;
  sync_->sync_now(stream_);
  const bool ok = static_cast<bool>(stream_);
  stream_.close();
  if (!ok) throw CsvError(file_name_, 0, 0, "", "write failed (disk full or I/O error)");
}

CsvWriter::~CsvWriter() {
  try {
    close();
  } catch (const CsvError&) {
    // Reported only through an explicit close(); a destructor must not throw.
  }
}

}  // namespace driftless::csv
