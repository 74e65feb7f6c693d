#pragma once
// The two inputs of driftless-replay: a tlog (or raw byte capture) holding DRIFTLESS_RAW_SAMPLE
// messages, or a raw.csv table. Both deliver run::RawRow with its 1-based stream index.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "driftless/runfiles/run_readers.hpp"
#include "driftless/recording/run_rows.hpp"

namespace driftless::replay {

enum class InputKind { recording, csv };

// .csv by extension, .tlog by extension; otherwise a file starting with printable text is a CSV.
InputKind detect_input_kind(const std::filesystem::path& path);

using SampleCallback = std::function<void(const run::RawRow& row, std::uint64_t sample_index)>;

struct InputReport {
  std::uint64_t samples = 0;
  std::uint64_t missing_samples = 0;        // recording: gaps in sample_seq
  std::optional<double> first_gap_t_s;      // where the replay stops being identical to the unit
  run::SkippedRows skipped;                 // csv with --skip-bad-rows; recording: samples check_raw_row refused
  std::vector<std::string> warnings;
  std::optional<std::uint32_t> unit_calibration_id;  // recording: DRIFTLESS_STATUS.calibration_id (last seen)
};

// Throws csv::CsvError (csv input, naming file, line and column) or std::runtime_error.
InputReport read_recording_samples(const std::filesystem::path& path, const SampleCallback& on_sample);
InputReport read_csv_samples(const std::filesystem::path& path, bool skip_bad_rows, const SampleCallback& on_sample);
// The same on a reader already open (on a file, or on a table in memory).
InputReport read_csv_samples(run::RawReader& reader, const SampleCallback& on_sample);

}  // namespace driftless::replay
