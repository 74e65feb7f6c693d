#include "driftless/csv/csv_reader.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <system_error>
#include <unordered_set>

namespace driftless::csv {
namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::string describe_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace

CsvReader::CsvReader(const std::filesystem::path& path, ReaderOptions options)
    : file_name_(path.string()), options_(options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(0, "is a directory, not a CSV file");
  stream_ = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*stream_) fail(0, "cannot open file for reading");
  read_header();
}

CsvReader::CsvReader(const CsvText& table, ReaderOptions options)
    : file_name_(table.name), options_(options), stream_(std::make_unique<std::istringstream>(table.text)) {
  read_header();
}

void CsvReader::read_header() {
  if (!read_line()) fail(0, "file is empty: a header row naming the columns is required");
  if (line_.starts_with("\xEF\xBB\xBF")) line_.erase(0, 3);  // spreadsheets save a UTF-8 BOM
  split_current_line();
  std::unordered_set<std::string_view> seen;
  header_.reserve(fields_.size());
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    std::string name{trim(fields_[i])};
    if (name.empty()) fail(i + 1, "header has an empty column name");
    header_.push_back(std::move(name));
  }
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (!seen.insert(header_[i]).second) fail(i + 1, "header names column '" + header_[i] + "' twice");
  }
  rows_read_ = 0;
}

std::string describe_torn_tail(const std::string& file_name, const TornTail& tail) {
  return file_name + ": ends inside line " + std::to_string(tail.line) + " (" + std::to_string(tail.bytes) +
         " bytes without a line end: its writer was cut off); that row is left out";
}

std::optional<std::size_t> CsvReader::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  return std::nullopt;
}

std::size_t CsvReader::require_column(std::string_view name) const {
  if (auto index = find_column(name)) return *index;
  throw CsvError(file_name_, 1, 0, std::string(name),
                 "no such column in the header (columns are: " + describe_list(header_) + ")");
}

bool CsvReader::read_line() {
  if (!std::getline(*stream_, line_)) {
    if (stream_->bad()) fail(0, "read error");
    return false;
  }
  ++line_number_;
  line_terminated_ = !stream_->eof();  // getline stopped at a line break, not at the end
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  return true;
}

bool CsvReader::next_row() {
  while (read_line()) {
    if (trim(line_).empty()) continue;
    if (!line_terminated_) {
      bool cut_off = options_.rows_end_with_newline;
      try {
        split_current_line();
        cut_off = cut_off || fields_.size() != header_.size();
      } catch (const CsvError&) {
        cut_off = true;  // an open quote
      }
      if (cut_off) {
        torn_tail_ = TornTail{line_number_, line_.size()};
        return false;
      }
      kept_unterminated_ = true;
      ++rows_read_;
      return true;
    }
    split_current_line();
    if (fields_.size() != header_.size()) {
      fail(0, "ragged row: " + std::to_string(fields_.size()) + " fields, but the header has " +
                  std::to_string(header_.size()));
    }
    ++rows_read_;
    return true;
  }
  return false;
}

void CsvReader::split_current_line() {
  fields_.clear();
  const char delimiter = options_.delimiter;
  if (line_.find('"') == std::string::npos) {
    std::string_view rest{line_};
    while (true) {
      const auto cut = rest.find(delimiter);
      fields_.push_back(rest.substr(0, cut));
      if (cut == std::string_view::npos) break;
      rest.remove_prefix(cut + 1);
    }
    return;
  }
  // Quoted fields: the unquoted text is never longer than the line, so reserving that much
  // up front keeps the views into `unquoted_` valid while it grows.
  unquoted_.clear();
  unquoted_.reserve(line_.size());
  std::size_t i = 0;
  while (true) {
    const std::size_t start = unquoted_.size();
    while (i < line_.size() && (line_[i] == ' ' || line_[i] == '\t')) ++i;
    if (i < line_.size() && line_[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line_.size()) {
        if (line_[i] == '"') {
          if (i + 1 < line_.size() && line_[i + 1] == '"') {
            unquoted_.push_back('"');
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        unquoted_.push_back(line_[i++]);
      }
      if (!closed) fail(fields_.size() + 1, "unterminated quoted field (line breaks inside quotes are not supported)");
      while (i < line_.size() && (line_[i] == ' ' || line_[i] == '\t')) ++i;
      if (i < line_.size() && line_[i] != delimiter) fail(fields_.size() + 1, "text after a closing quote");
    } else {
      while (i < line_.size() && line_[i] != delimiter) unquoted_.push_back(line_[i++]);
    }
    fields_.emplace_back(unquoted_.data() + start, unquoted_.size() - start);
    if (i >= line_.size()) break;
    ++i;  // the delimiter
  }
}

std::string_view CsvReader::text(std::size_t column) const {
  if (column >= fields_.size()) fail(column + 1, "no such field in this row");
  return fields_[column];
}

double CsvReader::number(std::size_t column) const {
  std::string_view cell = trim(text(column));
  if (cell.empty()) {
    if (options_.non_finite == NonFinitePolicy::keep_as_nan) return std::numeric_limits<double>::quiet_NaN();
    fail(column + 1, "empty cell where a number is required");
  }
  std::string_view digits = cell;
  if (digits.front() == '+') digits.remove_prefix(1);  // from_chars refuses an explicit plus
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) fail(column + 1, "number out of the range of a double '" + std::string(cell) + "'");
  if (ec != std::errc{} || end != digits.data() + digits.size()) {
    fail(column + 1, "not a number '" + std::string(cell) + "'");
  }
  if (!std::isfinite(value) && options_.non_finite == NonFinitePolicy::reject) {
    fail(column + 1, "non-finite value '" + std::string(cell) + "' (NaN and infinity are rejected)");
  }
  return value;
}

void CsvReader::fail(std::size_t field, std::string_view reason) const {
  std::string column;
  if (field > 0 && field <= header_.size()) column = header_[field - 1];
  throw CsvError(file_name_, line_number_, field, column, std::string(reason));
}

const std::vector<double>& NumericColumns::column(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return values[i];
  }
  throw CsvError("", 0, 0, std::string(name), "column was not read");
}

namespace {

// `expected_rows` only reserves memory, so a long recording is not copied on every doubling.
NumericColumns read_all_rows(CsvReader& reader, const std::vector<std::string>& names, std::size_t expected_rows) {
  std::vector<std::size_t> indices;
  indices.reserve(names.size());
  for (const auto& name : names) indices.push_back(reader.require_column(name));

  NumericColumns table;
  // Constructed, not copy-assigned: GCC 12 for aarch64 reports a false -Wnull-dereference
  // inside libstdc++ when a vector<string> is copy-assigned into an empty one.
  table.names = std::vector<std::string>(names);
  table.values.resize(names.size());
  for (auto& column : table.values) column.reserve(expected_rows);
  while (reader.next_row()) {
    for (std::size_t c = 0; c < indices.size(); ++c) table.values[c].push_back(reader.number(indices[c]));
  }
  if (reader.torn_tail()) table.torn_tail = describe_torn_tail(reader.file_name(), *reader.torn_tail());
  table.kept_unterminated_last_row = reader.kept_unterminated_last_row();
  if (reader.rows_read() == 0) {
    throw CsvError(reader.file_name(), reader.line_number(), 0, "", "header but no data rows");
  }
  return table;
}

std::size_t expected_rows(std::uintmax_t bytes, const CsvReader& reader) {
  if (reader.header().empty()) return 0;
  return static_cast<std::size_t>(bytes / (8 * reader.header().size() + 1));
}

}  // namespace

NumericColumns read_numeric_columns(const std::filesystem::path& path, const std::vector<std::string>& names,
                                    ReaderOptions options) {
  CsvReader reader(path, options);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  return read_all_rows(reader, names, ec ? 0 : expected_rows(bytes, reader));
}

NumericColumns read_numeric_columns(const CsvText& table, const std::vector<std::string>& names, ReaderOptions options) {
  CsvReader reader(table, options);
  return read_all_rows(reader, names, expected_rows(table.text.size(), reader));
}

}  // namespace driftless::csv
