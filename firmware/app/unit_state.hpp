#pragma once
// What the unit remembers across starts, so that a restart is visible in the stream
// (DRIFTLESS_STATUS.starts and .unclean_starts): how often it started, and how many of those
// starts followed a run that did not end cleanly (ended by the loop deadline or the service's
// watchdog, a crash, kill -9, a power cut). Kept in DIR/unit-state, DIR from --state-dir or
// $STATE_DIRECTORY (which systemd's StateDirectory= sets for the board's service).
#include <cstdint>
#include <optional>
#include <string>

namespace driftless::app {

struct StartRecord {
  std::uint32_t starts = 0;          // this one included
  std::uint32_t unclean_starts = 0;  // this one included when the previous run did not end cleanly
  bool previous_run_unclean = false;
};

class UnitStateFile {
 public:
  // Reads the file (absent: a first start; damaged: started afresh, said in `warning`) and writes
  // it back at once, synced, with this start counted and marked running. nullopt and `error`
  // when the folder cannot be written.
  static std::optional<UnitStateFile> start(const std::string& dir, std::string& warning, std::string& error);

  [[nodiscard]] const StartRecord& record() const { return record_; }
  // At a normal end: the next start is a clean one.
  void mark_clean_end();

 private:
  UnitStateFile(std::string path, StartRecord record) : path_(std::move(path)), record_(record) {}
  bool write(bool running) const;

  std::string path_;
  StartRecord record_;
};

}  // namespace driftless::app
