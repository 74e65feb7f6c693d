#pragma once
// What the unit remembers across starts, so that a restart is visible in the stream
// (DRIFTLESS_STATUS.starts and .unclean_starts): how often it started, and how many of those
// starts followed a run that did not end cleanly (ended by the loop deadline or the service's
// watchdog, a crash, kill -9, a power cut). Kept in DIR/unit-state, DIR from --state-dir or
// $STATE_DIRECTORY (which systemd's StateDirectory= sets for the board's service).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace driftless::app {

struct StartRecord {
  std::uint32_t starts = 0;          // this one included
  std::uint32_t unclean_starts = 0;  // this one included when the previous run did not end cleanly
  bool previous_run_unclean = false;
  // The last MAVLink signing timestamp the unit used or accepted, as saved (at least every 30 s):
  // a restarted unit never signs or accepts below it (the spec's stored timestamp), so a command
  // captured before the restart cannot be replayed after it.
  std::uint64_t signing_timestamp = 0;
};

class UnitStateFile {
 public:
  // Reads the file (absent: a first start; damaged: started afresh, said in `warning`) and writes
  // it back at once, synced, with this start counted and marked running. nullopt and `error`
  // when the folder cannot be written.
  static std::optional<UnitStateFile> start(const std::string& dir, std::string& warning, std::string& error);

  [[nodiscard]] const StartRecord& record() const { return record_; }
  // At a normal end: the next start is a clean one.
  void mark_clean_end(std::uint64_t signing_timestamp);
  // While running (from SigningTimeSaver's thread).
  void save_signing_time(std::uint64_t signing_timestamp);

 private:
  UnitStateFile(std::string path, StartRecord record) : path_(std::move(path)), record_(record) {}
  bool write(bool running) const;

  std::string path_;
  StartRecord record_;
};

// Saves the loop's latest signing time every `interval` on a thread of its own (the loop never
// waits for the disk), and once more when it goes.
class SigningTimeSaver {
 public:
  SigningTimeSaver(UnitStateFile& file, const std::atomic<std::uint64_t>& latest,
                   std::chrono::milliseconds interval = std::chrono::seconds(30));
  ~SigningTimeSaver();
  SigningTimeSaver(const SigningTimeSaver&) = delete;
  SigningTimeSaver& operator=(const SigningTimeSaver&) = delete;

 private:
  UnitStateFile& file_;
  const std::atomic<std::uint64_t>& latest_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

// Signing timestamps are 10 µs ticks; a saved one may be up to the save interval old.
inline constexpr std::uint64_t kSigningRestartMarginTicks = 60 * 100'000;

}  // namespace driftless::app
