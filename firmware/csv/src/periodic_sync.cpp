#include "driftless/csv/periodic_sync.hpp"

#include <fcntl.h>
#include <unistd.h>

namespace driftless::csv {

PeriodicSync::PeriodicSync(const std::filesystem::path& path, SyncIntervals intervals)
    : intervals_(intervals),
      fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)),
      next_flush_(Clock::now() + intervals.flush_interval),
      next_sync_(Clock::now() + intervals.sync_interval) {
  if (fd_ >= 0) syncer_ = std::thread([this] { run_syncs(); });
}

PeriodicSync::~PeriodicSync() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (syncer_.joinable()) syncer_.join();
  if (fd_ >= 0) ::close(fd_);
}

void PeriodicSync::run_syncs() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || requested_ > done_; });
    if (requested_ == done_) return;  // stopping with nothing asked for
    const std::uint64_t target = requested_;
    lock.unlock();
    if (::fdatasync(fd_) == 0) ++syncs_;
    lock.lock();
    done_ = target;
    wake_.notify_all();
  }
}

void PeriodicSync::after_write(std::ostream& out) {
  const Clock::time_point now = Clock::now();
  if (now < next_flush_) return;
  out.flush();
  next_flush_ = now + intervals_.flush_interval;
  if (now < next_sync_ || fd_ < 0) return;
  {
    const std::lock_guard lock(mutex_);
    ++requested_;
  }
  wake_.notify_all();
  next_sync_ = now + intervals_.sync_interval;
}

void PeriodicSync::wait_for_syncs() {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [this] { return done_ >= requested_; });
}

void PeriodicSync::sync_now(std::ostream& out) {
  out.flush();
  wait_for_syncs();
  if (fd_ >= 0 && ::fdatasync(fd_) == 0) ++syncs_;
  const Clock::time_point now = Clock::now();
  next_flush_ = now + intervals_.flush_interval;
  next_sync_ = now + intervals_.sync_interval;
}

}  // namespace driftless::csv
