#pragma once
// Writers for the run-folder files. Numbers are written round-trip exact, so a file read back
// gives the very doubles that were written. Errors are csv::CsvError naming the file.
#include <filesystem>

#include "driftless/csv/csv_writer.hpp"
#include "driftless/recording/run_rows.hpp"

namespace driftless::run {

class CorrectedWriter {
 public:
  explicit CorrectedWriter(const std::filesystem::path& path);
  void write(const CorrectedRow& row);
  void close() { csv_.close(); }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  csv::CsvWriter csv_;
  std::size_t rows_ = 0;
};

class BiasWriter {
 public:
  explicit BiasWriter(const std::filesystem::path& path);
  void write(const BiasRow& row);
  void close() { csv_.close(); }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  csv::CsvWriter csv_;
  std::size_t rows_ = 0;
};

class RawWriter {
 public:
  explicit RawWriter(const std::filesystem::path& path);
  void write(const RawRow& row);
  void close() { csv_.close(); }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  csv::CsvWriter csv_;
  std::size_t rows_ = 0;
};

class StatusWriter {
 public:
  explicit StatusWriter(const std::filesystem::path& path);
  void write(const StatusRow& row);
  void close() { csv_.close(); }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  csv::CsvWriter csv_;
  std::size_t rows_ = 0;
};

class TruthWriter {
 public:
  explicit TruthWriter(const std::filesystem::path& path);
  void write(const TruthRow& row);
  void close() { csv_.close(); }

 private:
  csv::CsvWriter csv_;
};

}  // namespace driftless::run
