#include "replay_inputs.hpp"

#include <fmt/format.h>

#include <cctype>
#include <fstream>

#include "driftless/mavlink/dialect.hpp"
#include "driftless/runfiles/mavlink_rows.hpp"
#include "driftless/runfiles/raw_row_check.hpp"
#include "driftless/runfiles/recorded_stream.hpp"

namespace driftless::replay {

InputKind detect_input_kind(const std::filesystem::path& path) {
  if (path.extension() == ".csv") return InputKind::csv;
  if (path.extension() == ".tlog") return InputKind::recording;
  std::ifstream in(path, std::ios::binary);
  char first[64] = {};
  in.read(first, sizeof first);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got == 0) return InputKind::csv;  // the CSV reader reports the empty file
  for (std::size_t i = 0; i < got; ++i) {
    const auto c = static_cast<unsigned char>(first[i]);
    if (!std::isprint(c) && c != '\n' && c != '\r' && c != '\t') return InputKind::recording;
  }
  return InputKind::csv;
}

InputReport read_recording_samples(const std::filesystem::path& path, const SampleCallback& on_sample) {
  InputReport report;
  std::optional<std::uint32_t> last_seq;
  std::optional<double> last_t_s;
  const run::RecordingRead read = run::read_recording(path, [&](const mav::Frame& frame, std::uint64_t) {
    if (const auto status = mav::decode<mav::msg::DriftlessStatus>(frame)) report.unit_calibration_id = status->calibration_id;
    const auto m = mav::decode<mav::msg::DriftlessRawSample>(frame);
    if (!m) return;
    const run::RawRow row = run::raw_row(*m);
    // A frame can pass its CRC and still carry a damaged sample (1 in 65 536 damaged frames do).
    if (const auto problem = run::check_raw_row(row, last_t_s)) {
      ++report.skipped.count;
      if (report.skipped.first_messages.size() < run::SkippedRows::kKeep)
        report.skipped.first_messages.push_back(fmt::format("{}: sample {}: {}: {}", path.string(), m->sample_seq,
                                                            run::raw_columns()[problem->column], problem->message));
      return;
    }
    last_t_s = row.t_s;
    if (last_seq && m->sample_seq != *last_seq + 1) {
      if (m->sample_seq > *last_seq) report.missing_samples += m->sample_seq - *last_seq - 1;
      if (!report.first_gap_t_s) report.first_gap_t_s = row.t_s;
    }
    last_seq = m->sample_seq;
    ++report.samples;
    on_sample(row, static_cast<std::uint64_t>(m->sample_seq) + 1);
  });
  report.warnings = read.warnings;
  if (read.stats.crc_errors > 0) {
    report.warnings.push_back(path.string() + ": " + std::to_string(read.stats.crc_errors) + " frames failed their CRC");
  }
  return report;
}

InputReport read_csv_samples(const std::filesystem::path& path, bool skip_bad_rows, const SampleCallback& on_sample) {
  run::RawReader reader(path, run::ReadOptions{.skip_bad_rows = skip_bad_rows});
  return read_csv_samples(reader, on_sample);
}

InputReport read_csv_samples(run::RawReader& reader, const SampleCallback& on_sample) {
  InputReport report;
  run::RawRow row;
  while (reader.next(row)) {
    ++report.samples;
    on_sample(row, report.samples);
  }
  report.skipped = reader.skipped();
  return report;
}

}  // namespace driftless::replay
