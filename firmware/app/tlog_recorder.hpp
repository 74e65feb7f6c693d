#pragma once
// --record: every frame the unit encodes, whether or not the link took it, as a standard tlog
// (8-byte big-endian µs timestamp, then the frame). On the simulated unit the timestamps are
// unit time, so a recording is reproducible bit for bit; on hardware they are wall-clock time,
// as MAVProxy writes them. Records reach the OS within a second and the disk within ten, so a
// killed run or a power cut leaves every record but the last few seconds' (periodic_sync.hpp).
#include <fstream>
#include <functional>
#include <string>

#include "driftless/firmware/stream_publisher.hpp"
#include "driftless/csv/periodic_sync.hpp"
#include "driftless/recording/tlog.hpp"

namespace driftless::app {

class TlogRecorder final : public fw::FrameSink {
 public:
  TlogRecorder(const std::string& path, std::function<std::uint64_t()> timestamp_us);
  void on_frame(std::span<const std::uint8_t> frame) override;
  // Flushes; false when anything failed to write (disk full), which the program reports.
  bool close();
  bool ok() const { return ok_; }
  std::uint64_t records() const { return writer_.records_written(); }

 private:
  std::ofstream out_;
  csv::PeriodicSync sync_;
  mav::TlogWriter writer_;
  std::function<std::uint64_t()> timestamp_us_;
  bool ok_;
};

}  // namespace driftless::app
