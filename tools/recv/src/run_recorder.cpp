#include "run_recorder.hpp"

#include <stdexcept>

#include "driftless/csv/csv_error.hpp"
#include "driftless/runfiles/recorded_stream.hpp"

namespace driftless::recv {

RunRecorder::RunRecorder(const std::optional<std::filesystem::path>& out_dir,
                         const std::optional<std::filesystem::path>& tlog_path)
    : out_dir_(out_dir), tlog_path_(tlog_path) {
  if (out_dir_) {
    std::error_code ec;
    created_out_dir_ = !std::filesystem::exists(*out_dir_);
    std::filesystem::create_directories(*out_dir_, ec);
    if (ec) throw std::runtime_error(out_dir_->string() + ": cannot create the output folder: " + ec.message());
    corrected_ = std::make_unique<run::CorrectedWriter>(*out_dir_ / run::kCorrectedFile);
    bias_ = std::make_unique<run::BiasWriter>(*out_dir_ / run::kBiasFile);
    raw_ = std::make_unique<run::RawWriter>(*out_dir_ / run::kRawFile);
    status_ = std::make_unique<run::StatusWriter>(*out_dir_ / run::kStatusFile);
  }
  if (tlog_path_) {
    tlog_stream_.open(*tlog_path_, std::ios::binary | std::ios::trunc);
    if (!tlog_stream_) throw std::runtime_error(tlog_path_->string() + ": cannot open for writing");
    tlog_ = std::make_unique<mav::TlogWriter>(tlog_stream_);
    tlog_sync_ = std::make_unique<csv::PeriodicSync>(*tlog_path_);
  }
}

void RunRecorder::on_frame(const mav::Frame& frame, std::uint64_t timestamp_us) {
  rows_.on_frame(frame);
  if (tlog_ && !tlog_failed_ && !tlog_->write(timestamp_us, run::frame_bytes(frame))) tlog_failed_ = true;
  if (tlog_) tlog_sync_->after_write(tlog_stream_);
}

void RunRecorder::corrected(const run::CorrectedRow& row) {
  if (corrected_) corrected_->write(row);
  if (also_ != nullptr) also_->corrected(row);
}
void RunRecorder::bias(const run::BiasRow& row) {
  if (bias_) bias_->write(row);
  if (also_ != nullptr) also_->bias(row);
}
void RunRecorder::raw(const run::RawRow& row) {
  if (raw_) raw_->write(row);
  if (also_ != nullptr) also_->raw(row);
}
void RunRecorder::status(const run::StatusRow& row) {
  if (status_) status_->write(row);
  if (also_ != nullptr) also_->status(row);
}

void RunRecorder::finish() {
  rows_.finish();
  if (corrected_) corrected_->close();
  if (bias_) bias_->close();
  if (raw_) raw_->close();
  if (status_) status_->close();
  if (tlog_) {
    tlog_sync_->sync_now(tlog_stream_);
    tlog_stream_.close();
    if (tlog_failed_ || tlog_stream_.fail()) {
      throw std::runtime_error(tlog_path_->string() + ": write failed (disk full or I/O error)");
    }
  }
}

void RunRecorder::discard() {
  std::error_code ec;  // best effort: what cannot be removed stays, and was already reported as empty
  if (out_dir_) {
    try {
      corrected_->close();
      bias_->close();
      raw_->close();
      status_->close();
    } catch (const csv::CsvError&) {
      // The files are removed below: a failed flush of an empty file changes nothing.
    }
    for (const char* name : {run::kCorrectedFile, run::kBiasFile, run::kRawFile, run::kStatusFile}) {
      std::filesystem::remove(*out_dir_ / name, ec);
    }
    if (created_out_dir_ && std::filesystem::is_empty(*out_dir_, ec)) std::filesystem::remove(*out_dir_, ec);
  }
  if (tlog_) {
    tlog_stream_.close();
    std::filesystem::remove(*tlog_path_, ec);
  }
}

std::string RunRecorder::written_text() const {
  std::string text;
  const auto line = [&text](const std::filesystem::path& path, std::size_t count, const char* unit) {
    text += "  " + path.string() + " (" + std::to_string(count) + " " + unit + ")\n";
  };
  if (out_dir_) {
    line(*out_dir_ / run::kCorrectedFile, corrected_->rows(), "rows");
    line(*out_dir_ / run::kBiasFile, bias_->rows(), "rows");
    line(*out_dir_ / run::kRawFile, raw_->rows(), "rows");
    line(*out_dir_ / run::kStatusFile, status_->rows(), "rows");
  }
  if (tlog_) line(*tlog_path_, static_cast<std::size_t>(tlog_->records_written()), "records");
  if (text.empty()) text = "  nothing (give --out DIR and/or --tlog FILE to record)\n";
  return text;
}

}  // namespace driftless::recv
