#pragma once
// The raw samples of one recording of the procedure: a tlog (or raw byte capture) holding
// DRIFTLESS_RAW_SAMPLE messages as `driftless --record` writes it, or a run folder's raw.csv.
#include <filesystem>
#include <string>
#include <vector>

#include "driftless/recording/run_rows.hpp"

namespace driftless::cal {

struct Recording {
  std::string source;
  std::vector<run::RawRow> rows;       // in stream order
  std::vector<std::string> warnings;   // damage the reader worked around
};

// Throws csv::CsvError or std::runtime_error naming the file; an empty recording is an error.
Recording read_calibration_recording(const std::filesystem::path& path);

}  // namespace driftless::cal
