#include "driftless/runfiles/run_readers.hpp"

#include <cmath>

#include "driftless/runfiles/raw_row_check.hpp"

namespace driftless::run {
namespace {

Vec3 take3(const std::vector<double>& v, std::size_t& k) {
  const Vec3 out{v[k], v[k + 1], v[k + 2]};
  k += 3;
  return out;
}

std::string describe(const csv::CsvError& e) { return e.what(); }


csv::ReaderOptions csv_options(const ReadOptions& options) {
  // Run files are ours: every row ends with a line break, so one without it was cut off.
  return csv::ReaderOptions{',', options.allow_nan ? csv::NonFinitePolicy::keep_as_nan : csv::NonFinitePolicy::reject, true};
}

// A torn last row, said where a caller collects notes.
template <typename Reader>
void note_torn_tail(const Reader& reader, std::vector<std::string>* notes) {
  if (notes != nullptr && reader.skipped().torn_tail) notes->push_back(*reader.skipped().torn_tail);
}

}  // namespace

NumericRowReader::NumericRowReader(const std::filesystem::path& path, const std::vector<std::string>& columns,
                                   ReadOptions options, std::size_t optional_from)
    : csv_(path, csv_options(options)), names_(columns), options_(options) {
  find_columns(optional_from);
}

NumericRowReader::NumericRowReader(const csv::CsvText& table, const std::vector<std::string>& columns, ReadOptions options,
                                   std::size_t optional_from)
    : csv_(table, csv_options(options)), names_(columns), options_(options) {
  find_columns(optional_from);
}

void NumericRowReader::find_columns(std::size_t optional_from) {
  index_.reserve(names_.size());
  for (std::size_t k = 0; k < names_.size(); ++k) {
    if (k >= optional_from) index_.push_back(csv_.find_column(names_[k]).value_or(kAbsent));
    else index_.push_back(csv_.require_column(names_[k]));
  }
}

bool NumericRowReader::next(std::vector<double>& values) {
  values.resize(index_.size());
  while (true) {
    try {
      if (!csv_.next_row()) {
        if (const auto& torn = csv_.torn_tail()) skipped_.torn_tail = csv::describe_torn_tail(csv_.file_name(), *torn);
        return false;
      }
      for (std::size_t k = 0; k < index_.size(); ++k) values[k] = index_[k] == kAbsent ? 0.0 : csv_.number(index_[k]);
      return true;
    } catch (const csv::CsvError& e) {
      // An unreadable file (I/O error) is never a skippable row.
      if (!options_.skip_bad_rows || e.line() == 0) throw;
      count_skipped(e);
    }
  }
}

void NumericRowReader::refuse_row(std::size_t k, const std::string& reason) {
  const csv::CsvError error(csv_.file_name(), csv_.line_number(), index_[k] + 1, names_[k], reason);
  if (!options_.skip_bad_rows) throw error;
  count_skipped(error);
}

void NumericRowReader::count_skipped(const csv::CsvError& e) {
  ++skipped_.count;
  if (skipped_.first_messages.size() < SkippedRows::kKeep) skipped_.first_messages.push_back(describe(e));
}

long long NumericRowReader::whole_number(std::size_t k, long long max) const {
  if (index_[k] == kAbsent) return 0;  // an optional column the file does not have
  const double value = csv_.number(index_[k]);
  if (!(value >= 0.0) || value > static_cast<double>(max) || std::floor(value) != value) {
    throw csv::CsvError(csv_.file_name(), csv_.line_number(), index_[k] + 1, names_[k],
                        "expected a whole number from 0 to " + std::to_string(max) + ", got '" +
                            std::string(csv_.text(index_[k])) + "'");
  }
  return static_cast<long long>(value);
}

// A sensor that delivered nothing for a sample has "nan" in its fields, so raw.csv always allows it.
// sensor2_offset_s, the last column, came later: a file without it reads as offset 0.
RawReader::RawReader(const std::filesystem::path& path, ReadOptions options)
    : reader_(path, raw_columns(), ReadOptions{options.skip_bad_rows, true}, raw_columns().size() - 1) {}
RawReader::RawReader(const csv::CsvText& table, ReadOptions options)
    : reader_(table, raw_columns(), ReadOptions{options.skip_bad_rows, true}, raw_columns().size() - 1) {}

bool RawReader::next(RawRow& row) {
  while (reader_.next(values_)) {
    row.t_s = values_[0];
    row.command_rad = {values_[1], values_[2]};
    std::size_t k = 3;
    row.gyro_radps[0] = take3(values_, k);
    row.accel_mps2[0] = take3(values_, k);
    row.gyro_radps[1] = take3(values_, k);
    row.accel_mps2[1] = take3(values_, k);
    row.temp_c = {values_[k], values_[k + 1]};
    row.sensor2_offset_s = values_[k + 2];
    if (const auto problem = check_raw_row(row, last_t_s_)) {
      reader_.refuse_row(problem->column, problem->message);
      continue;
    }
    last_t_s_ = row.t_s;
    return true;
  }
  return false;
}

std::vector<CorrectedRow> read_corrected_file(const std::filesystem::path& path, std::vector<std::string>* notes) {
  NumericRowReader reader(path, corrected_columns());
  std::vector<double> v;
  std::vector<CorrectedRow> rows;
  while (reader.next(v)) {
    CorrectedRow row;
    std::size_t k = 1;
    row.t_s = v[0];
    row.gyro_radps = take3(v, k);
    row.accel_mps2 = take3(v, k);
    row.flags = static_cast<std::uint16_t>(reader.whole_number(k, 0xFFFF));
    rows.push_back(row);
  }
  note_torn_tail(reader, notes);
  return rows;
}

std::vector<BiasRow> read_bias_file(const std::filesystem::path& path, std::vector<std::string>* notes) {
  NumericRowReader reader(path, bias_columns());
  std::vector<double> v;
  std::vector<BiasRow> rows;
  while (reader.next(v)) {
    BiasRow row;
    std::size_t k = 1;
    row.t_s = v[0];
    for (PerSensor3* group : {&row.gyro_bias_radps, &row.accel_bias_mps2, &row.gyro_sigma_radps, &row.accel_sigma_mps2}) {
      (*group)[0] = take3(v, k);
      (*group)[1] = take3(v, k);
    }
    rows.push_back(row);
  }
  note_torn_tail(reader, notes);
  return rows;
}

std::vector<StatusRow> read_status_file(const std::filesystem::path& path, std::vector<std::string>* notes) {
  NumericRowReader reader(path, status_columns(), {}, kStatusOptionalFrom);
  std::vector<double> v;
  std::vector<StatusRow> rows;
  constexpr long long kU32 = 0xFFFFFFFFLL;
  while (reader.next(v)) {
    StatusRow row;
    row.t_s = v[0];
    row.schedule_state = static_cast<std::uint8_t>(reader.whole_number(1, 0xFF));
    row.output_flags = static_cast<std::uint16_t>(reader.whole_number(2, 0xFFFF));
    row.calibration_id = static_cast<std::uint32_t>(reader.whole_number(3, kU32));
    row.rotation_enabled = reader.whole_number(4, 1) == 1;
    row.servos_held_out = static_cast<std::uint8_t>(reader.whole_number(5, 0xFF));
    std::size_t k = 6;
    for (std::uint32_t* counter : {&row.gyro_updates, &row.accel_updates, &row.gyro_rejected_updates,
                                   &row.accel_rejected_updates, &row.pairing_drops, &row.tx_frames_dropped,
                                   &row.i2c_errors[0], &row.i2c_errors[1], &row.sensor_resets[0], &row.sensor_resets[1],
                                   &row.data_ready_timeouts, &row.data_ready_spurious, &row.clock_steps,
                                   &row.samples_timed_by_read[0], &row.samples_timed_by_read[1]}) {
      *counter = static_cast<std::uint32_t>(reader.whole_number(k++, kU32));
    }
    rows.push_back(row);
  }
  note_torn_tail(reader, notes);
  return rows;
}

std::vector<RawRow> read_raw_file(const std::filesystem::path& path, std::vector<std::string>* notes) {
  RawReader reader(path);
  std::vector<RawRow> rows;
  RawRow row;
  while (reader.next(row)) rows.push_back(row);
  note_torn_tail(reader, notes);
  return rows;
}

std::vector<TruthRow> read_truth_file(const std::filesystem::path& path, std::vector<std::string>* notes) {
  // Files from before the filter columns have the others only. NaN means "not known": allowed in
  // the filter columns and in the sensors' bias columns (a replay of a real part's recording knows
  // its motion, not its biases: driftless-pair-recording), never in the motion or the time.
  const std::vector<std::string>& filter = truth_filter_bias_columns();
  const bool has_filter = csv::CsvReader(path).find_column(filter.front()).has_value();
  std::vector<std::string> columns(truth_columns().begin(), truth_columns().end() - static_cast<std::ptrdiff_t>(filter.size()));
  const std::size_t base_count = columns.size();
  if (has_filter) columns.insert(columns.end(), filter.begin(), filter.end());
  ReadOptions options;
  options.allow_nan = true;
  NumericRowReader reader(path, columns, options);
  constexpr std::size_t kFirstBiasColumn = 9;  // t_s, ω (3), f (3), θ (2), then bg1, bg2, ba1, ba2
  std::vector<double> v;
  std::vector<TruthRow> rows;
  while (reader.next(v)) {
    bool refused = false;
    for (std::size_t c = 0; c < v.size() && !refused; ++c) {
      const bool bias_column = c >= kFirstBiasColumn && c < kFirstBiasColumn + 12;
      if (std::isinf(v[c]) || (c < base_count && !bias_column && std::isnan(v[c]))) {
        reader.refuse_row(c, "not a finite number");  // throws: this reader does not skip rows
        refused = true;
      }
    }
    if (refused) continue;
    TruthRow row;
    std::size_t k = 1;
    row.t_s = v[0];
    row.omega_radps = take3(v, k);
    row.force_mps2 = take3(v, k);
    row.theta_rad = {v[k], v[k + 1]};
    k += 2;
    for (PerSensor3* group : {&row.gyro_bias_radps, &row.accel_bias_mps2}) {
      (*group)[0] = take3(v, k);
      (*group)[1] = take3(v, k);
    }
    row.temp_c = {v[k], v[k + 1]};
    k += 2;
    if (has_filter) {
      for (PerSensor3* group : {&row.filter_gyro_bias_radps, &row.filter_accel_bias_mps2}) {
        (*group)[0] = take3(v, k);
        (*group)[1] = take3(v, k);
      }
    }
    rows.push_back(row);
  }
  note_torn_tail(reader, notes);
  return rows;
}

}  // namespace driftless::run
