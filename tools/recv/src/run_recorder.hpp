#pragma once
// Where driftless-recv puts what it receives: the run folder's CSV files (when --out is given)
// and a tlog (when --tlog is given), both optional.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "driftless/csv/periodic_sync.hpp"
#include "driftless/mavlink/frame.hpp"
#include "driftless/recording/tlog.hpp"
#include "driftless/recording/run_writers.hpp"
#include "driftless/runfiles/stream_rows.hpp"

namespace driftless::recv {

class RunRecorder final : public run::RowSink {
 public:
  // Creates the folder and files. Throws std::runtime_error / csv::CsvError naming the path.
  RunRecorder(const std::optional<std::filesystem::path>& out_dir, const std::optional<std::filesystem::path>& tlog_path);

  // One decoded frame, stamped for the tlog (µs since the Unix epoch).
  void on_frame(const mav::Frame& frame, std::uint64_t timestamp_us);
  // Removes what the constructor created (the files, and the folder when it made it and it is
  // empty then): for a stream that delivered nothing.
  void discard();
  // Every row written is also handed to `sink` (the live view's feed); nullptr: none.
  void also_send_rows_to(run::RowSink* sink) { also_ = sink; }
  // Flushes and closes everything; throws when a write failed.
  void finish();

  [[nodiscard]] const run::StreamRows& rows() const { return rows_; }
  // "out/corrected.csv (1200 rows)" lines for the summary.
  [[nodiscard]] std::string written_text() const;

  void corrected(const run::CorrectedRow& row) override;
  void bias(const run::BiasRow& row) override;
  void raw(const run::RawRow& row) override;
  void status(const run::StatusRow& row) override;

 private:
  std::optional<std::filesystem::path> out_dir_;
  bool created_out_dir_ = false;
  std::optional<std::filesystem::path> tlog_path_;
  std::unique_ptr<run::CorrectedWriter> corrected_;
  std::unique_ptr<run::BiasWriter> bias_;
  std::unique_ptr<run::RawWriter> raw_;
  std::unique_ptr<run::StatusWriter> status_;
  std::ofstream tlog_stream_;
  std::unique_ptr<mav::TlogWriter> tlog_;
  std::unique_ptr<csv::PeriodicSync> tlog_sync_;
  bool tlog_failed_ = false;
  run::RowSink* also_ = nullptr;
  run::StreamRows rows_{*this};
};

}  // namespace driftless::recv
