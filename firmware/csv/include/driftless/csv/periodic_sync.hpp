#pragma once
// How much a file being written loses when its writer dies: handed to the OS at least every
// `flush_interval` (so a killed process, kill -9 or a crash, loses at most that much) and forced
// to the disk with fdatasync() at least every `sync_interval` (so a power cut loses at most that
// much, with the file system's journal keeping the file itself consistent). Rows and records are
// written whole, so what survives ends at most in one torn row or record, which the readers
// report and leave out (docs/reliability.md, "Power cuts").
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <thread>

namespace driftless::csv {

struct SyncIntervals {
  std::chrono::milliseconds flush_interval{1000};
  std::chrono::milliseconds sync_interval{10000};
};

class PeriodicSync {
 public:
  using Clock = std::chrono::steady_clock;

  // `path`: the file `out` writes (opened once more, read-only, for fdatasync: a sync flushes the
  // file's data whichever descriptor wrote it).
  PeriodicSync(const std::filesystem::path& path, SyncIntervals intervals = {});
  ~PeriodicSync();
  PeriodicSync(const PeriodicSync&) = delete;
  PeriodicSync& operator=(const PeriodicSync&) = delete;

  // After each row or record: flushes when due, and when a sync is due asks a thread of its own
  // for it, so the writer (the firmware's loop) never waits for the disk. Cheap otherwise.
  void after_write(std::ostream& out);
  // Flush and sync now, waiting for the disk (at close).
  void sync_now(std::ostream& out);
  [[nodiscard]] std::uint64_t syncs() const { return syncs_.load(); }
  // Waits until every sync asked for so far is done (tests).
  void wait_for_syncs();

 private:
  void run_syncs();

  SyncIntervals intervals_;
  int fd_ = -1;
  Clock::time_point next_flush_;
  Clock::time_point next_sync_;
  std::atomic<std::uint64_t> syncs_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::uint64_t requested_ = 0;  // syncs asked for; guarded by mutex_
  std::uint64_t done_ = 0;
  bool stop_ = false;
  std::thread syncer_;
};

}  // namespace driftless::csv
