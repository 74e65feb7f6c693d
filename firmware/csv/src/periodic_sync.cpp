#include "driftless/csv/periodic_sync.hpp"

#include <fcntl.h>
#include <unistd.h>

namespace driftless::csv {

PeriodicSync::PeriodicSync(const std::filesystem::path& path, SyncIntervals intervals)
    : intervals_(intervals),
      fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)),
      next_flush_(Clock::now() + intervals.flush_interval),
      next_sync_(Clock::now() + intervals.sync_interval) {}

PeriodicSync::~PeriodicSync() {
  if (fd_ >= 0) ::close(fd_);
}

void PeriodicSync::after_write(std::ostream& out) {
  const Clock::time_point now = Clock::now();
  if (now < next_flush_) return;
  out.flush();
  next_flush_ = now + intervals_.flush_interval;
  if (now < next_sync_) return;
  if (fd_ >= 0 && ::fdatasync(fd_) == 0) ++syncs_;
  next_sync_ = now + intervals_.sync_interval;
}

void PeriodicSync::sync_now(std::ostream& out) {
  out.flush();
  if (fd_ >= 0 && ::fdatasync(fd_) == 0) ++syncs_;
  const Clock::time_point now = Clock::now();
  next_flush_ = now + intervals_.flush_interval;
  next_sync_ = now + intervals_.sync_interval;
}

}  // namespace driftless::csv
