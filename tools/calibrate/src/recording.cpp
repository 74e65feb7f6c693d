#include "driftless/calibrate/recording.hpp"

#include <stdexcept>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/runfiles/mavlink_rows.hpp"
#include "driftless/runfiles/recorded_stream.hpp"
#include "driftless/runfiles/run_readers.hpp"

namespace driftless::cal {

Recording read_calibration_recording(const std::filesystem::path& path) {
  Recording recording;
  recording.source = path.string();
  if (path.extension() == ".csv") {
    run::RawReader reader(path, run::ReadOptions{.allow_nan = true});
    run::RawRow row;
    while (reader.next(row)) recording.rows.push_back(row);
  } else {
    std::uint64_t missing = 0;
    std::optional<std::uint32_t> last_seq;
    const run::RecordingRead read = run::read_recording(path, [&](const mav::Frame& frame, std::uint64_t) {
      const auto m = mav::decode<mav::msg::DriftlessRawSample>(frame);
      if (!m) return;
      if (last_seq && m->sample_seq > *last_seq + 1) missing += m->sample_seq - *last_seq - 1;
      last_seq = m->sample_seq;
      recording.rows.push_back(run::raw_row(*m));
    });
    recording.warnings = read.warnings;
    if (missing > 0) {
      recording.warnings.push_back(path.string() + ": " + std::to_string(missing) +
                                   " raw samples missing from the stream (the windows around them are dropped)");
    }
  }
  if (recording.rows.empty()) {
    throw std::runtime_error(path.string() + ": no raw samples (DRIFTLESS_RAW_SAMPLE messages or raw.csv rows)");
  }
  return recording;
}

}  // namespace driftless::cal
